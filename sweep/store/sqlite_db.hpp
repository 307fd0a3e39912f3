// An owned SQLite connection and a transaction guard: the only place that opens and closes
// sqlite3 handles, so a failed open or a forgotten rollback cannot leak through the store.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include "sweep/store/statement.hpp"
#include "sweep/store/store_error.hpp"

struct sqlite3;

namespace sandpile::store {

enum class OpenMode {
  read_write_create,  // the scheduler's connection; creates the file when missing
  read_write,         // an existing file only
  read_only,          // SQLITE_OPEN_READONLY: `query`, `export` and merge inputs
};

class SqliteDb {
 public:
  SqliteDb(const std::filesystem::path& path, OpenMode mode);
  SqliteDb(SqliteDb&&) noexcept = default;
  SqliteDb& operator=(SqliteDb&&) noexcept = default;
  ~SqliteDb();

  sqlite3* handle() const { return db_.get(); }
  const std::string& path() const { return path_; }
  bool read_only() const { return mode_ == OpenMode::read_only; }

  // Runs one or more statements that return no rows (DDL, pragmas, BEGIN/COMMIT).
  void exec(std::string_view sql);
  Statement prepare(std::string_view sql);
  // The statements every run executes are compiled once per connection and kept: a sweep of
  // short runs would otherwise spend a good part of its store time in SQLite's parser.
  ReusedStatement reuse(std::string_view sql);

  void set_busy_timeout(std::chrono::milliseconds timeout);
  // Persistent on the file; must come after the file was accepted, since it writes the header.
  void enable_wal();
  std::int64_t changes() const;

  // Throws StoreError "<path>: <what>: <sqlite message>".
  [[noreturn]] void fail(std::string_view what) const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const;
  };
  struct Cached {
    Statement statement;
    bool in_use = false;
  };
  std::unique_ptr<sqlite3, Closer> db_;
  std::string path_;
  OpenMode mode_ = OpenMode::read_only;
  // Declared after db_, so its statements are finalised before the connection closes.
  std::unordered_map<std::string, Cached> cache_;
};

// BEGIN IMMEDIATE takes the write lock up front: in WAL mode a deferred transaction that
// later writes can fail with SQLITE_BUSY_SNAPSHOT without ever calling the busy handler.
class Transaction {
 public:
  enum class Kind { immediate, deferred };
  explicit Transaction(SqliteDb& db, Kind kind = Kind::immediate);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();  // rolls back unless committed

  void commit();

 private:
  SqliteDb* db_;
  bool open_ = true;
};

// Formats "<path>: <what>" the same way every store error does.
[[noreturn]] void throw_store_error(std::string_view path, std::string_view what);

}  // namespace sandpile::store
