// A prepared statement with typed bind/step/column, finalised on destruction, so the store's
// SQL reads as data flow instead of return-code checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3_stmt;

namespace sandpile::store {

class SqliteDb;

enum class ColumnType { integer, real, text, blob, null };

class Statement {
 public:
  // `persistent` tells SQLite the statement will be kept and reused (SQLITE_PREPARE_PERSISTENT).
  Statement(SqliteDb& db, std::string_view sql, bool persistent = false);
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based, as in SQLite. NaN binds as NULL (SQLite has no NaN).
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, std::span<const std::byte> value);
  Statement& bind(int index, std::nullopt_t);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind(index, std::nullopt);
  }
  // Binds parameters 1, 2, ... in order.
  template <typename... Args>
  Statement& bind_all(const Args&... args) {
    int index = 0;
    (bind(++index, args), ...);
    return *this;
  }

  // True while a row is available; false once the statement is done.
  bool step();
  // Steps a statement that must not return rows (INSERT/UPDATE/DELETE).
  void run();
  // Ready for new bindings; keeps the compiled statement.
  void reset();

  int column_count() const;
  std::string column_name(int column) const;
  ColumnType column_type(int column) const;
  bool column_is_null(int column) const { return column_type(column) == ColumnType::null; }
  std::int64_t column_int(int column) const;
  double column_double(int column) const;  // NULL reads as NaN
  std::string column_text(int column) const;
  std::optional<std::string> column_optional_text(int column) const;
  std::vector<std::byte> column_blob(int column) const;

  // sqlite3_stmt_readonly: the statement makes no direct change to the database file.
  bool read_only() const;
  std::string sql() const;
  sqlite3_stmt* handle() const { return stmt_; }

 private:
  [[noreturn]] void fail(std::string_view what) const;
  void check_bind(int rc, int index) const;

  sqlite3_stmt* stmt_ = nullptr;
};

// A statement from the connection's cache (SqliteDb::reuse), used for one call. Going out of
// scope resets it and clears its bindings, so a cached SELECT never keeps a read snapshot open
// between uses, and the next user starts clean.
class ReusedStatement {
 public:
  ReusedStatement(Statement& cached, bool& in_use) : statement_(&cached), in_use_(&in_use) {
    in_use = true;
  }
  explicit ReusedStatement(Statement&& own) : own_(std::move(own)), statement_(&*own_) {}
  ReusedStatement(const ReusedStatement&) = delete;
  ReusedStatement& operator=(const ReusedStatement&) = delete;
  ~ReusedStatement();

  Statement* operator->() const { return statement_; }
  Statement& operator*() const { return *statement_; }

 private:
  std::optional<Statement> own_;  // set when the cached one was already in use
  Statement* statement_;
  bool* in_use_ = nullptr;
};

}  // namespace sandpile::store
