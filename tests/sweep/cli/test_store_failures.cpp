// The store's own failures named as such (issue 35, items 6 and 7): a store missing one of its
// tables is refused when it is opened, by the table's name; a write the store refuses in the
// middle of a run ends that run's lease (pending again), exits 1 with SQLite's message and never
// speaks of another process; a folder given as the store is called a folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"
#include "sweep/store/sqlite_db.hpp"

namespace sandpile::cli::testing {
namespace {

void alter(const std::filesystem::path& db, const std::string& sql) {
  store::SqliteDb connection(db, store::OpenMode::read_write);
  connection.exec(sql);
}

TEST(StoreFailures, AStoreMissingATableIsRefusedAtOpenByItsName) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q").status, 0);
  for (const std::string table : {"results", "checkpoints", "snapshots"}) {
    std::filesystem::copy_file(dir / "r.sqlite", dir / (table + ".sqlite"));
    alter(dir / (table + ".sqlite"), "DROP TABLE " + table);
    const std::string bytes = read_file(dir / (table + ".sqlite"));
    for (const std::string& command :
         {"status " + table + ".sqlite", "run tiny.toml -q --db " + table + ".sqlite",
          "query " + table + ".sqlite 'SELECT 1'"}) {
      const Ran r = run_in(dir, command);
      EXPECT_EQ(r.status, 1) << command << ": " << r.err;
      EXPECT_TRUE(has(r.err, "without its table \"" + table + "\"")) << command << ": " << r.err;
      EXPECT_FALSE(has(r.err, "no such table")) << r.err;
      EXPECT_FALSE(has(r.err, "another process")) << r.err;
    }
    EXPECT_EQ(read_file(dir / (table + ".sqlite")), bytes) << table;
  }
}

// A trigger makes every insert of a result fail as a full disk would, at the end of each run.
TEST(StoreFailures, AWriteRefusedMidRunEndsTheLeaseAndExitsOneWithTheSqliteMessage) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  // Share 0 done and share 1 registered but pending; then every result insert is refused.
  ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q --shard 0/2").status, 0);
  alter(dir / "r.sqlite",
        "CREATE TRIGGER refuse BEFORE INSERT ON results BEGIN SELECT RAISE(ABORT, 'refused by "
        "the test'); END");
  const Ran r = run_in(dir, "run tiny.toml --db r.sqlite --threads 1");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "refused by the test")) << r.err;
  EXPECT_TRUE(has(r.err, "pending again")) << r.err;
  EXPECT_FALSE(has(r.err, "another process")) << r.err;
  const Ran left =
      run_in(dir,
             "query r.sqlite \"SELECT status, ifnull(lease_owner, '-') AS lease FROM runs ORDER BY "
             "status\" --csv");
  ASSERT_EQ(left.status, 0) << left.err;
  EXPECT_EQ(left.out, "status,lease\ndone,-\npending,-\n");
}

TEST(StoreFailures, AFolderGivenAsTheStoreIsCalledAFolder) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  std::filesystem::create_directory(dir / "results");
  // (status, query and the other read commands refuse a folder as a usage error, exit 2.)
  for (const std::string command :
       {"run tiny.toml -q --db results", "check tiny.toml --db results"}) {
    const Ran r = run_in(dir, command);
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_TRUE(has(r.err, "results: is a folder")) << command << ": " << r.err;
    EXPECT_FALSE(has(r.err, "disk I/O error")) << r.err;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir / "results"));
}

TEST(StoreFailures, AFileThatIsNoDatabaseIsStillCalledSo) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  write_file(dir / "notes.sqlite", std::string(4096, 'x'));
  const Ran r = run_in(dir, "run tiny.toml -q --db notes.sqlite");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "corrupt, truncated or another kind of file")) << r.err;
  EXPECT_EQ(read_file(dir / "notes.sqlite"), std::string(4096, 'x'));
}

}  // namespace
}  // namespace sandpile::cli::testing
