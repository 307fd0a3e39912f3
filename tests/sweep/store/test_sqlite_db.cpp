// The RAII layer: opening, typed statements, transactions and busy handling on real files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <limits>

#include "store_test_support.hpp"
#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

TEST(SqliteDb, OpenFailureNamesTheFile) {
  TempDir dir;
  const auto missing = dir.file("no-such-dir/results.sqlite");
  try {
    SqliteDb db(missing, OpenMode::read_write_create);
    FAIL() << "opened a file in a missing directory";
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr(missing.string()));
  }
}

TEST(SqliteDb, ReadOnlyOpenDoesNotCreateTheFile) {
  TempDir dir;
  const auto path = dir.file("absent.sqlite");
  EXPECT_THROW(SqliteDb(path, OpenMode::read_only), StoreError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(SqliteDb, StatementBindsAndReadsEveryType) {
  TempDir dir;
  SqliteDb db(dir.file("types.sqlite"), OpenMode::read_write_create);
  db.exec("CREATE TABLE t (i INTEGER, r REAL, s TEXT, b BLOB, n REAL)");
  const std::vector<std::byte> blob{std::byte{0}, std::byte{0xFF}, std::byte{0x10}};
  db.prepare("INSERT INTO t VALUES (?1, ?2, ?3, ?4, ?5)")
      .bind_all(std::int64_t{-9'007'199'254'740'993}, 0.1, std::string_view("σ = 0.1\n"),
                std::span<const std::byte>(blob), std::numeric_limits<double>::quiet_NaN())
      .run();
  Statement select = db.prepare("SELECT i, r, s, b, n, typeof(n) FROM t");
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_int(0), -9'007'199'254'740'993);
  EXPECT_EQ(select.column_double(1), 0.1);
  EXPECT_EQ(select.column_text(2), "σ = 0.1\n");
  EXPECT_EQ(select.column_blob(3), blob);
  // SQLite has no NaN: it is stored as NULL and read back as NaN.
  EXPECT_TRUE(select.column_is_null(4));
  EXPECT_TRUE(std::isnan(select.column_double(4)));
  EXPECT_EQ(select.column_text(5), "null");
  EXPECT_FALSE(select.step());
}

// The connection's statement cache: one compiled statement per SQL text, handed back reset,
// without stale bindings, and not busy, so a half-read SELECT holds no read snapshot.
TEST(SqliteDb, ReusedStatementsComeBackResetAndUnbound) {
  SqliteDb db(":memory:", OpenMode::read_write_create);
  db.exec("CREATE TABLE t (v INTEGER); INSERT INTO t VALUES (1), (2), (3)");
  const std::string sql = "SELECT v FROM t WHERE v >= ?1 ORDER BY v";
  sqlite3_stmt* first = nullptr;
  {
    ReusedStatement select = db.reuse(sql);
    select->bind_all(2);
    ASSERT_TRUE(select->step());  // stopped half-way: rows remain
    EXPECT_EQ(select->column_int(0), 2);
    first = select->handle();
  }
  ReusedStatement again = db.reuse(sql);
  EXPECT_EQ(again->handle(), first);  // the same compiled statement
  EXPECT_EQ(sqlite3_stmt_busy(again->handle()), 0);
  // Its parameter was cleared: NULL matches no row.
  EXPECT_FALSE(again->step());
}

// A caller that asks for a statement another caller is still stepping gets its own.
TEST(SqliteDb, ANestedReuseOfTheSameSqlGetsItsOwnStatement) {
  SqliteDb db(":memory:", OpenMode::read_write_create);
  db.exec("CREATE TABLE t (v INTEGER); INSERT INTO t VALUES (1), (2)");
  const std::string sql = "SELECT v FROM t ORDER BY v";
  ReusedStatement outer = db.reuse(sql);
  ASSERT_TRUE(outer->step());
  {
    ReusedStatement inner = db.reuse(sql);
    EXPECT_NE(inner->handle(), outer->handle());
    ASSERT_TRUE(inner->step());
    EXPECT_EQ(inner->column_int(0), 1);
  }
  // The outer one went on where it was.
  ASSERT_TRUE(outer->step());
  EXPECT_EQ(outer->column_int(0), 2);
}

TEST(SqliteDb, EmptyBlobIsNotNull) {
  SqliteDb db(":memory:", OpenMode::read_write_create);
  Statement select = db.prepare("SELECT typeof(?1), length(?1)");
  select.bind(1, std::span<const std::byte>());
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_text(0), "blob");
  EXPECT_EQ(select.column_int(1), 0);
}

TEST(SqliteDb, SecondStatementInOnePrepareIsRefused) {
  SqliteDb db(":memory:", OpenMode::read_write_create);
  EXPECT_THROW(db.prepare("SELECT 1; SELECT 2"), StoreError);
  EXPECT_NO_THROW(db.prepare("SELECT 1; -- trailing comment\n"));
}

TEST(SqliteDb, SqlErrorNamesFileAndStatement) {
  TempDir dir;
  const auto path = dir.file("errors.sqlite");
  SqliteDb db(path, OpenMode::read_write_create);
  try {
    db.prepare("SELECT * FROM missing_table");
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr(path.string()));
    EXPECT_THAT(error.what(), HasSubstr("missing_table"));
  }
}

TEST(Transaction, RollsBackWhenNotCommitted) {
  TempDir dir;
  SqliteDb db(dir.file("tx.sqlite"), OpenMode::read_write_create);
  db.exec("CREATE TABLE t (x INTEGER)");
  try {
    Transaction transaction(db);
    db.exec("INSERT INTO t VALUES (1)");
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  {
    Transaction transaction(db);
    db.exec("INSERT INTO t VALUES (2)");
    transaction.commit();
  }
  Statement select = db.prepare("SELECT group_concat(x) FROM t");
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_text(0), "2");
}

TEST(Transaction, WriterWaitsForBusyTimeoutThenFailsWithTheFileName) {
  TempDir dir;
  const auto path = dir.file("busy.sqlite");
  SqliteDb first(path, OpenMode::read_write_create);
  first.enable_wal();
  first.exec("CREATE TABLE t (x INTEGER)");
  SqliteDb second(path, OpenMode::read_write);
  second.set_busy_timeout(std::chrono::milliseconds(50));
  Transaction holding(first);
  const auto start = std::chrono::steady_clock::now();
  try {
    Transaction blocked(second);
    FAIL() << "two writers held BEGIN IMMEDIATE at once";
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr(path.string()));
    EXPECT_THAT(error.what(), HasSubstr("locked"));
  }
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(40));
  // Readers are not blocked by the writer in WAL mode.
  Statement read = second.prepare("SELECT count(*) FROM t");
  EXPECT_TRUE(read.step());
}

TEST(SqliteDb, WalModeIsPersistent) {
  TempDir dir;
  const auto path = dir.file("wal.sqlite");
  {
    SqliteDb db(path, OpenMode::read_write_create);
    db.enable_wal();
    db.exec("CREATE TABLE t (x INTEGER)");
  }
  SqliteDb db(path, OpenMode::read_only);
  Statement mode = db.prepare("PRAGMA journal_mode");
  ASSERT_TRUE(mode.step());
  EXPECT_EQ(mode.column_text(0), "wal");
}

}  // namespace
}  // namespace sandpile::store
