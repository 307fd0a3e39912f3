// Prepared statements over the SQLite C API; errors carry the file name and the SQL.
#include "sweep/store/statement.hpp"

#include <fmt/format.h>
#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <utility>

#include "sweep/store/read_interrupt.hpp"
#include "sweep/store/sqlite_db.hpp"

namespace sandpile::store {

Statement::Statement(SqliteDb& db, std::string_view sql, bool persistent) {
  const char* tail = nullptr;
  const int rc = sqlite3_prepare_v3(db.handle(), sql.data(), static_cast<int>(sql.size()),
                                    persistent ? SQLITE_PREPARE_PERSISTENT : 0, &stmt_, &tail);
  if (rc != SQLITE_OK) {
    db.fail(fmt::format("preparing \"{}\"", sql));
  }
  if (stmt_ == nullptr) {
    throw_store_error(db.path(), fmt::format("\"{}\" contains no SQL statement", sql));
  }
  const std::string_view rest(tail, static_cast<std::size_t>(sql.data() + sql.size() - tail));
  if (rest.find_first_not_of(" \t\r\n;") != std::string_view::npos) {
    // Only whitespace may follow; a second statement would silently never run.
    sqlite3_stmt* next = nullptr;
    const char* ignored = nullptr;
    sqlite3_prepare_v2(db.handle(), rest.data(), static_cast<int>(rest.size()), &next, &ignored);
    const bool another = next != nullptr;
    sqlite3_finalize(next);
    if (another) {
      sqlite3_finalize(stmt_);
      stmt_ = nullptr;
      throw_store_error(
          db.path(), fmt::format("\"{}\" holds more than one statement; run one at a time", sql));
    }
  }
}

Statement::Statement(Statement&& other) noexcept : stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    stmt_ = std::exchange(other.stmt_, nullptr);
  }
  return *this;
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

void Statement::fail(std::string_view what) const {
  sqlite3* db = sqlite3_db_handle(stmt_);
  const char* file = sqlite3_db_filename(db, "main");
  throw_store_error(file != nullptr && *file != '\0' ? file : ":memory:",
                    fmt::format("{} \"{}\": {} (SQLite code {})", what, sqlite3_sql(stmt_),
                                sqlite3_errmsg(db), sqlite3_extended_errcode(db)));
}

void Statement::check_bind(int rc, int index) const {
  if (rc != SQLITE_OK) fail(fmt::format("binding parameter {} of", index));
}

Statement& Statement::bind(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(stmt_, index, value), index);
  return *this;
}

Statement& Statement::bind(int index, double value) {
  check_bind(std::isnan(value) ? sqlite3_bind_null(stmt_, index)
                               : sqlite3_bind_double(stmt_, index, value),
             index);
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  check_bind(
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
      index);
  return *this;
}

Statement& Statement::bind(int index, std::span<const std::byte> value) {
  // A zero-length span may carry a null pointer, which SQLite would store as NULL.
  static constexpr std::byte empty{};
  const void* data = value.empty() ? &empty : value.data();
  check_bind(sqlite3_bind_blob64(stmt_, index, data, value.size(), SQLITE_TRANSIENT), index);
  return *this;
}

Statement& Statement::bind(int index, std::nullopt_t) {
  check_bind(sqlite3_bind_null(stmt_, index), index);
  return *this;
}

bool Statement::step() {
  int rc = 0;
  {
    const ReadInProgress reading(sqlite3_db_handle(stmt_));
    rc = sqlite3_step(stmt_);
  }
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  if (rc == SQLITE_INTERRUPT && read_interrupted_by() != 0)
    fail(fmt::format("stopped by signal {} while running", read_interrupted_by()));
  fail("running");
}

void Statement::run() {
  if (step()) fail("expected no rows from");
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

int Statement::column_count() const {
  return sqlite3_column_count(stmt_);
}

std::string Statement::column_name(int column) const {
  const char* name = sqlite3_column_name(stmt_, column);
  return name != nullptr ? name : "";
}

ColumnType Statement::column_type(int column) const {
  switch (sqlite3_column_type(stmt_, column)) {
    case SQLITE_INTEGER:
      return ColumnType::integer;
    case SQLITE_FLOAT:
      return ColumnType::real;
    case SQLITE_TEXT:
      return ColumnType::text;
    case SQLITE_BLOB:
      return ColumnType::blob;
    default:
      return ColumnType::null;
  }
}

std::int64_t Statement::column_int(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::column_double(int column) const {
  if (column_is_null(column)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::column_text(int column) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  return text != nullptr ? std::string(text, static_cast<std::size_t>(size)) : std::string();
}

std::optional<std::string> Statement::column_optional_text(int column) const {
  if (column_is_null(column)) return std::nullopt;
  return column_text(column);
}

std::vector<std::byte> Statement::column_blob(int column) const {
  const auto* data = static_cast<const std::byte*>(sqlite3_column_blob(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  if (data == nullptr) return {};
  return {data, data + size};
}

bool Statement::read_only() const {
  return sqlite3_stmt_readonly(stmt_) != 0;
}

std::string Statement::sql() const {
  return sqlite3_sql(stmt_);
}

ReusedStatement::~ReusedStatement() {
  if (in_use_ == nullptr) return;
  statement_->reset();
  *in_use_ = false;
}

}  // namespace sandpile::store
