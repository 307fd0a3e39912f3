// Which files the store accepts, refuses (untouched) or migrates, and what a new file holds.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <sstream>

#include "store_test_support.hpp"
#include "sweep/store/drop_table.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {
namespace {

using ::testing::HasSubstr;
using testing::read_bytes;
using testing::TempDir;

std::int64_t integer(SqliteDb& db, std::string_view sql) {
  Statement statement = db.prepare(sql);
  EXPECT_TRUE(statement.step()) << sql;
  return statement.column_int(0);
}

std::string text(SqliteDb& db, std::string_view sql) {
  Statement statement = db.prepare(sql);
  EXPECT_TRUE(statement.step()) << sql;
  return statement.column_text(0);
}

// Opening must fail with a message containing `expected`, and leave the file byte-identical.
void expect_refused_untouched(const std::filesystem::path& path, std::string_view expected) {
  const std::string before = read_bytes(path);
  try {
    ResultStore store(path);
    FAIL() << "opened " << path;
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr(path.string()));
    EXPECT_THAT(error.what(), HasSubstr(std::string(expected)));
  }
  EXPECT_EQ(read_bytes(path), before) << "a refused file was modified";
  EXPECT_THROW(open_store_read_only(path), StoreError);
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Schema, NewFileCarriesTheIdentityPragmasAndWal) {
  TempDir dir;
  const auto path = dir.file("new.sqlite");
  { ResultStore store(path); }
  SqliteDb db(path, OpenMode::read_only);
  EXPECT_EQ(integer(db, "PRAGMA application_id"), 0x534E4450);
  EXPECT_EQ(integer(db, "PRAGMA user_version"), schema_version);
  EXPECT_EQ(text(db, "PRAGMA journal_mode"), "wal");
  // The id reads as ASCII "SNDP" in the file header (offset 68, big-endian).
  EXPECT_EQ(read_bytes(path).substr(68, 4), "SNDP");
  std::set<std::string> objects;
  Statement names = db.prepare(
      "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') AND name NOT LIKE 'sqlite%'");
  while (names.step()) objects.insert(names.column_text(0));
  const std::set<std::string> expected{"studies",
                                       "runs",
                                       "study_runs",
                                       "drops",
                                       "results",
                                       "checkpoints",
                                       "snapshots",
                                       "analyses",
                                       "run_summary",
                                       "study_progress",
                                       "mean_slope_by_l_over_r"};
  EXPECT_EQ(objects, expected);
}

TEST(Schema, ReopeningAStoreWritesNothing) {
  TempDir dir;
  const auto path = dir.file("reopen.sqlite");
  testing::make_store_with_data(path);
  const std::string before = read_bytes(path);
  { ResultStore store(path); }
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Schema, ForeignApplicationIdIsRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("other-app.sqlite");
  {
    SqliteDb db(path, OpenMode::read_write_create);
    db.exec("PRAGMA application_id = 1196444487");  // "GPKG", a GeoPackage
    db.exec("CREATE TABLE features (id INTEGER PRIMARY KEY, geometry BLOB)");
    db.exec("INSERT INTO features (geometry) VALUES (x'0102')");
  }
  expect_refused_untouched(path, "GPKG");
}

TEST(Schema, ForeignTablesWithoutApplicationIdAreRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("plain.sqlite");
  {
    SqliteDb db(path, OpenMode::read_write_create);
    db.exec("CREATE TABLE runs (id TEXT, note TEXT)");
    db.exec("INSERT INTO runs VALUES ('a', 'someone else''s runs table')");
  }
  expect_refused_untouched(path, "not a sandpile result store");
}

TEST(Schema, RandomBytesAreRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("random.sqlite");
  std::mt19937 random(42);
  std::string bytes(16384, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xFFu);
  testing::write_bytes(path, bytes);
  expect_refused_untouched(path, "cannot be read as an SQLite database");
}

TEST(Schema, TruncatedStoreIsRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("truncated.sqlite");
  testing::make_store_with_data(path);
  const std::string whole = read_bytes(path);
  ASSERT_GT(whole.size(), 8 * 4096u);
  testing::write_bytes(path, whole.substr(0, whole.size() / 2));
  expect_refused_untouched(path, "");
}

TEST(Schema, DamagedDataPagesAreFoundByQuickCheckAndRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("damaged.sqlite");
  testing::make_store_with_data(path);
  std::vector<std::int64_t> pages;
  std::int64_t page_size = 0;
  {
    // Only pages of the drops table, so the header and schema still read and only the
    // integrity check can notice.
    SqliteDb db(path, OpenMode::read_only);
    page_size = integer(db, "PRAGMA page_size");
    Statement leaves =
        db.prepare("SELECT pageno FROM dbstat WHERE name = 'drops' AND pagetype = 'leaf'");
    while (leaves.step()) pages.push_back(leaves.column_int(0));
  }
  ASSERT_GE(pages.size(), 3u);
  std::string bytes = read_bytes(path);
  for (std::size_t k = 1; k < 3; ++k) {
    const auto offset = static_cast<std::size_t>((pages[k] - 1) * page_size);
    for (std::size_t j = 8; j < 200; ++j) bytes[offset + j] = static_cast<char>(0xA5);
  }
  testing::write_bytes(path, bytes);
  expect_refused_untouched(path, "quick_check");
}

TEST(Schema, NewerSchemaVersionIsRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("newer.sqlite");
  testing::make_store_with_data(path, 1, 5);
  {
    SqliteDb db(path, OpenMode::read_write);
    db.exec(fmt::format("PRAGMA user_version = {}", schema_version + 1));
  }
  expect_refused_untouched(path, "newer sandpile");
}

TEST(Schema, SandpileIdWithVersionZeroIsRefusedUntouched) {
  TempDir dir;
  const auto path = dir.file("v0.sqlite");
  {
    SqliteDb db(path, OpenMode::read_write_create);
    db.exec(fmt::format("PRAGMA application_id = {}", application_id));
    db.exec("CREATE TABLE runs (id TEXT)");
  }
  expect_refused_untouched(path, "schema version 0");
}

TEST(Schema, EmptyFileBecomesAStore) {
  TempDir dir;
  const auto path = dir.file("empty.sqlite");
  testing::write_bytes(path, "");
  { ResultStore store(path); }
  SqliteDb db(path, OpenMode::read_only);
  EXPECT_EQ(integer(db, "PRAGMA user_version"), schema_version);
}

// The migration mechanism with a step this build does not have: it runs inside the caller's
// transaction, bumps user_version, and a failing step leaves the file as it was.
TEST(Schema, MigrationStepsRunInOrderAndFailuresRollBack) {
  TempDir dir;
  const auto path = dir.file("migrate.sqlite");
  testing::make_store_with_data(path, 1, 3);
  std::vector<Migration> steps(migrations().begin(), migrations().end());
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(schema_version));

  steps.push_back({schema_version + 1, "a broken step", [](SqliteDb& db) {
                     db.exec("ALTER TABLE runs ADD COLUMN note TEXT");
                     db.exec("THIS IS NOT SQL");
                   }});
  {
    SqliteDb db = open_store(path);
    Transaction transaction(db);
    EXPECT_THROW(apply_migrations(db, schema_version, steps), StoreError);
  }
  {
    SqliteDb db(path, OpenMode::read_only);
    EXPECT_EQ(integer(db, "PRAGMA user_version"), schema_version);
    EXPECT_EQ(integer(db, "SELECT count(*) FROM pragma_table_info('runs') WHERE name = 'note'"), 0);
  }

  steps.back() = {schema_version + 1, "add a note column",
                  [](SqliteDb& db) { db.exec("ALTER TABLE runs ADD COLUMN note TEXT"); }};
  {
    SqliteDb db = open_store(path);
    Transaction transaction(db);
    apply_migrations(db, schema_version, steps);
    transaction.commit();
  }
  SqliteDb db(path, OpenMode::read_only);
  EXPECT_EQ(integer(db, "PRAGMA user_version"), schema_version + 1);
  EXPECT_EQ(integer(db, "SELECT count(*) FROM pragma_table_info('runs') WHERE name = 'note'"), 1);
  EXPECT_EQ(integer(db, "SELECT count(*) FROM drops"), 3);
}

// A file written before schema version 2 (no position index) is migrated on open, its rows kept.
TEST(Schema, VersionOneFileGainsThePositionIndex) {
  TempDir dir;
  const auto path = dir.file("v1.sqlite");
  testing::make_store_with_data(path, 3, 2);
  {
    SqliteDb db(path, OpenMode::read_write);
    db.exec("DROP INDEX study_runs_by_position");
    db.exec("PRAGMA user_version = 1");
  }
  { ResultStore store(path); }
  SqliteDb db(path, OpenMode::read_only);
  EXPECT_EQ(integer(db, "PRAGMA user_version"), 2);
  EXPECT_EQ(integer(db,
                    "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND "
                    "name = 'study_runs_by_position'"),
            1);
  EXPECT_EQ(integer(db, "SELECT count(*) FROM drops"), 6);
  EXPECT_EQ(integer(db, "SELECT count(*) FROM runs WHERE status = 'done'"), 3);
}

TEST(Schema, MeanSlopeViewGivesMeanCountAndStandardError) {
  TempDir dir;
  const auto path = dir.file("views.sqlite");
  const std::vector<double> slopes{30, 20, 32, 21, 34, 23};  // alternating L/r 2.5, 9.657
  {
    ResultStore store(path);
    store.register_study("shape", "text", testing::sample_runs(6));
    for (const double slope : slopes) {
      const auto claim = store.claim_next("shape", "w", std::chrono::seconds(60));
      ASSERT_TRUE(claim);
      const auto results = testing::sample_results(slope);
      store.finish_run({claim->run_id, "w", {}, results, 1, "h", "v"});
    }
  }
  SqliteDb db = open_store_read_only(path);
  Statement view = db.prepare(
      "SELECT l_over_r, runs, slope_mean_deg, slope_stderr_deg FROM mean_slope_by_l_over_r "
      "WHERE study = 'shape' ORDER BY l_over_r");
  for (const auto& [l_over_r, values] : {std::pair{2.5, std::vector<double>{30, 32, 34}},
                                         std::pair{9.657, std::vector<double>{20, 21, 23}}}) {
    double mean = 0;
    for (const double v : values) mean += v / 3;
    double squares = 0;
    for (const double v : values) squares += (v - mean) * (v - mean);
    ASSERT_TRUE(view.step());
    EXPECT_EQ(view.column_double(0), l_over_r);
    EXPECT_EQ(view.column_int(1), 3);
    EXPECT_NEAR(view.column_double(2), mean, 1e-12);
    EXPECT_NEAR(view.column_double(3), std::sqrt(squares / 2 / 3), 1e-12);
  }
  EXPECT_FALSE(view.step());
  EXPECT_EQ(integer(db, "SELECT count(*) FROM run_summary WHERE status = 'done'"), 6);
  EXPECT_EQ(integer(db, "SELECT done FROM study_progress WHERE study = 'shape'"), 6);
}

}  // namespace
}  // namespace sandpile::store
