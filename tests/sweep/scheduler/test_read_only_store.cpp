// Reading a store where one may not write: a study directory shared read-only on a cluster.
// Root ignores directory permissions, so as root the commands run as the unprivileged user
// 65534 (setpriv); as any other user they run as that user. The store lies in a directory
// of mode 555, in WAL mode, without -wal or -shm files, as `sandpile run` leaves it.
#include <gtest/gtest.h>
#include <pwd.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>

#include "scheduler_test_support.hpp"

namespace sandpile::scheduler::test {
namespace {

constexpr uid_t unprivileged = 65534;

struct ReadOnlyStore : ::testing::Test {
  TempDir dir;
  std::filesystem::path shared = dir / "shared";
  std::filesystem::path db = shared / "r.sqlite";
  std::filesystem::path study = write_file(dir / "small.toml", small_study_text("small", "", 4));

  void SetUp() override {
    if (::geteuid() == 0 && ::getpwuid(unprivileged) == nullptr) {
      GTEST_SKIP() << "running as root and there is no user " << unprivileged
                   << " to read the store as: directory permissions cannot be tested";
    }
    std::filesystem::create_directories(shared);
    const ProcessResult filled =
        run_sandpile({"run", study.string(), "--db", db.string(), "--threads", "2"}, dir);
    ASSERT_EQ(filled.exit_code, 0) << filled.output;
    ASSERT_FALSE(std::filesystem::exists(db.string() + "-wal"));
    using std::filesystem::perms;
    std::filesystem::permissions(dir.path(), perms::owner_all | perms::group_read |
                                                 perms::group_exec | perms::others_read |
                                                 perms::others_exec);
    std::filesystem::permissions(
        study, perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
    std::filesystem::permissions(shared, perms::owner_read | perms::owner_exec | perms::group_read |
                                             perms::group_exec | perms::others_read |
                                             perms::others_exec);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::permissions(shared, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
  }

  // `sandpile args...` as a user who cannot write `shared`.
  ProcessResult as_reader(const std::vector<std::string>& args) {
    const auto log = dir / "reader.log";
    if (::geteuid() != 0) return wait_for(spawn(args, log), log);
    std::vector<std::string> full{fmt::format("--reuid={}", unprivileged),
                                  fmt::format("--regid={}", unprivileged), "--clear-groups",
                                  SANDPILE_BINARY};
    full.insert(full.end(), args.begin(), args.end());
    return wait_for(spawn(full, log, "setpriv"), log);
  }
};

TEST_F(ReadOnlyStore, EveryReadCommandWorksAndLeavesTheDirectoryAsItWas) {
  const auto before = file_bytes(db);
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  std::filesystem::permissions(out, std::filesystem::perms::all);
  // Read as the reader too: a reader who may write the directory leaves -wal and -shm behind.
  const ProcessResult id =
      as_reader({"query", db.string(), "SELECT min(id) AS id FROM runs", "--csv"});
  ASSERT_EQ(id.exit_code, 0) << id.output;
  const std::string run = id.output.substr(id.output.find('\n') + 1, 8);
  const std::vector<std::vector<std::string>> commands{
      {"status", db.string()},
      {"status", db.string(), "--run", run},
      {"query", db.string(), "SELECT count(*) AS n FROM drops"},
      {"check", study.string(), "--db", db.string()},
      {"export", db.string(), "run_summary"},
      {"snapshot", db.string(), "--run", run},
      // Its plots go beside the store by default; here, to a folder the reader may write.
      {"analyze", "slope", db.string(), "--plot", (out / "slope").string()},
  };
  for (const auto& command : commands) {
    const ProcessResult r = as_reader(command);
    EXPECT_EQ(r.exit_code, 0) << fmt::format("{}", fmt::join(command, " ")) << "\n" << r.output;
    EXPECT_EQ(r.output.find("corrupt"), std::string::npos) << r.output;
  }
  const ProcessResult query =
      as_reader({"query", db.string(), "SELECT count(*) AS n FROM drops", "--csv"});
  EXPECT_NE(query.output.find("n\n24\n"), std::string::npos) << query.output;
  EXPECT_EQ(file_bytes(db), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(shared),
                          std::filesystem::directory_iterator()),
            1);
}

// The commands that write: refused as a read-only location, never called corrupt, so that
// nobody deletes a good store for it (issue 35, item 7).
TEST_F(ReadOnlyStore, WritingCommandsNameTheReadOnlyLocationNotCorruption) {
  const auto before = file_bytes(db);
  const auto copy = dir / "copy.sqlite";
  std::filesystem::copy_file(db, copy);
  const std::vector<std::vector<std::string>> commands{
      {"forget", db.string(), "--study", "small", "--yes"},
      {"run", study.string(), "--db", db.string(), "--retry-failed"},
      {"merge", db.string(), copy.string()},
  };
  for (const auto& command : commands) {
    const ProcessResult r = as_reader(command);
    EXPECT_EQ(r.exit_code, 1) << fmt::format("{}", fmt::join(command, " ")) << "\n" << r.output;
    EXPECT_NE(r.output.find("read-only location"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("corrupt"), std::string::npos) << r.output;
  }
  EXPECT_EQ(file_bytes(db), before);
}

TEST_F(ReadOnlyStore, ACorruptFileIsStillCalledCorrupt) {
  using std::filesystem::perms;
  std::filesystem::permissions(shared, perms::owner_all, std::filesystem::perm_options::add);
  std::vector<std::byte> bytes = file_bytes(db);
  for (std::size_t k = 0; k < 100; ++k) bytes[k] = std::byte{0x5a};  // the header, overwritten
  const auto broken = shared / "broken.sqlite";
  {
    std::ofstream out(broken, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  std::filesystem::permissions(
      broken, perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
  std::filesystem::permissions(shared,
                               perms::owner_write | perms::group_write | perms::others_write,
                               std::filesystem::perm_options::remove);
  const ProcessResult r = as_reader({"status", broken.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("it is corrupt, truncated or another kind of file"), std::string::npos)
      << r.output;
}

TEST_F(ReadOnlyStore, AWriteAheadLogThatCannotBeReadIsExplained) {
  using std::filesystem::perms;
  std::filesystem::permissions(shared, perms::owner_all, std::filesystem::perm_options::add);
  write_file(db.string() + "-wal", std::string(4096, '\1'));
  std::filesystem::permissions(db.string() + "-wal",
                               perms::owner_read | perms::group_read | perms::others_read);
  std::filesystem::permissions(shared,
                               perms::owner_write | perms::group_write | perms::others_write,
                               std::filesystem::perm_options::remove);
  const ProcessResult r = as_reader({"status", db.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("wal_checkpoint"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sandpile::scheduler::test
