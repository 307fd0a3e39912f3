// Connection lifetime and the transaction guard over the SQLite C API.
#include "sweep/store/sqlite_db.hpp"

#include <fmt/format.h>
#include <sqlite3.h>

#include "sweep/store/open_failure.hpp"
#include "sweep/store/read_interrupt.hpp"
#include "sweep/store/read_only_location.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

int open_flags(OpenMode mode) {
  // FULLMUTEX: the scheduler's writer connection may be handed between threads.
  const int common = SQLITE_OPEN_FULLMUTEX | SQLITE_OPEN_URI;
  switch (mode) {
    case OpenMode::read_write_create:
      return common | SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    case OpenMode::read_write:
      return common | SQLITE_OPEN_READWRITE;
    case OpenMode::read_only:
      return common | SQLITE_OPEN_READONLY;
  }
  return common | SQLITE_OPEN_READONLY;
}

// A path that happens to start with "file:" must not be read as a URI.
std::string plain_filename(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.starts_with("file:")) return "./" + text;
  return text;
}

}  // namespace

void throw_store_error(std::string_view path, std::string_view what) {
  throw StoreError(fmt::format("{}: {}", path, what));
}

void SqliteDb::Closer::operator()(sqlite3* db) const {
  forget_interruptible(db);  // before the handle can go: a signal must not reach a closed one
  // close_v2 defers the close until outstanding statements are finalised instead of failing.
  sqlite3_close_v2(db);
}

SqliteDb::SqliteDb(const std::filesystem::path& path, OpenMode mode)
    : path_(path.string()), mode_(mode) {
  require_regular_or_missing(path);
  sqlite3* raw = nullptr;
  // Read-only connections go through a URI: in a directory we cannot write, a WAL file is
  // opened immutable (read_only_location.hpp). A missing file stays SQLite's to report.
  const std::string filename = mode == OpenMode::read_only && std::filesystem::exists(path)
                                   ? read_only_uri(path, read_access(path))
                                   : plain_filename(path);
  const int rc = sqlite3_open_v2(filename.c_str(), &raw, open_flags(mode), nullptr);
  db_.reset(raw);
  if (rc != SQLITE_OK) {
    const char* message = raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc);
    throw_store_error(
        path_, fmt::format("cannot open ({}): {}",
                           mode == OpenMode::read_only ? "read-only" : "read-write", message));
  }
  sqlite3_extended_result_codes(raw, 1);
}

SqliteDb::~SqliteDb() = default;

void SqliteDb::fail(std::string_view what) const {
  const int code = sqlite3_extended_errcode(db_.get());
  throw_store_error(path_,
                    fmt::format("{}: {} (SQLite code {})", what, sqlite3_errmsg(db_.get()), code));
}

void SqliteDb::exec(std::string_view sql) {
  const std::string text(sql);
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    const std::string detail = message != nullptr ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    const std::string_view head = sql.substr(0, 60);
    throw_store_error(path_, fmt::format("executing \"{}{}\": {} (SQLite code {})", head,
                                         sql.size() > head.size() ? "..." : "", detail,
                                         sqlite3_extended_errcode(db_.get())));
  }
}

Statement SqliteDb::prepare(std::string_view sql) {
  return Statement(*this, sql);
}

ReusedStatement SqliteDb::reuse(std::string_view sql) {
  auto found = cache_.find(std::string(sql));
  if (found == cache_.end()) {
    found = cache_.emplace(std::string(sql), Cached{Statement(*this, sql, true)}).first;
  }
  Cached& cached = found->second;
  // A statement already stepping (a caller nested inside another's use) gets its own copy.
  if (cached.in_use) return ReusedStatement(Statement(*this, sql));
  return ReusedStatement(cached.statement, cached.in_use);
}

void SqliteDb::set_busy_timeout(std::chrono::milliseconds timeout) {
  if (sqlite3_busy_timeout(db_.get(), static_cast<int>(timeout.count())) != SQLITE_OK) {
    fail("setting the busy timeout");
  }
}

void SqliteDb::enable_wal() {
  Statement pragma(*this, "PRAGMA journal_mode=WAL");
  if (!pragma.step() || pragma.column_text(0) != "wal") {
    throw_store_error(path_,
                      "could not switch to WAL journal mode (is the file on a network "
                      "file system without shared-memory support?)");
  }
  // NORMAL is durable against a killed process in WAL mode; only a power loss can drop the
  // last commits, and never corrupts the file.
  exec("PRAGMA synchronous=NORMAL");
}

std::int64_t SqliteDb::changes() const {
  return sqlite3_changes64(db_.get());
}

Transaction::Transaction(SqliteDb& db, Kind kind) : db_(&db) {
  db_->reuse(kind == Kind::immediate ? "BEGIN IMMEDIATE" : "BEGIN")->run();
}

Transaction::~Transaction() {
  if (open_) {
    // A failing rollback means SQLite already rolled back (e.g. after SQLITE_FULL); nothing
    // can be done about it in a destructor.
    sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::commit() {
  db_->reuse("COMMIT")->run();
  open_ = false;
}

}  // namespace sandpile::store
