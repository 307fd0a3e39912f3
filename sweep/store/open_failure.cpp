#include "sweep/store/open_failure.hpp"

#include <fmt/format.h>
#include <sqlite3.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <system_error>

#include "sweep/store/sqlite_db.hpp"

namespace sandpile::store {

namespace {

std::filesystem::path folder_of(const std::filesystem::path& path) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

bool writable(const std::filesystem::path& path) {
  return ::access(path.c_str(), W_OK) == 0;
}

bool no_space_left(const std::filesystem::path& path) {
  struct statvfs fs {};
  return ::statvfs(folder_of(path).c_str(), &fs) == 0 && fs.f_bavail == 0;
}

}  // namespace

OpenFailure classify_open_failure(const std::filesystem::path& path, int code) {
  const int primary = code & 0xFF;
  const bool location_read_only =
      !writable(folder_of(path)) || (std::filesystem::exists(path) && !writable(path));
  if (primary == SQLITE_READONLY || (primary == SQLITE_CANTOPEN && location_read_only))
    return OpenFailure::read_only_location;
  if (primary == SQLITE_FULL || (primary == SQLITE_IOERR && no_space_left(path)))
    return OpenFailure::disk_full;
  if (primary == SQLITE_IOERR) return OpenFailure::io_error;
  return OpenFailure::not_a_store_file;
}

void throw_open_failure(const SqliteDb& db, const std::string& what) {
  const int code = sqlite3_extended_errcode(db.handle());
  const std::string message = sqlite3_errmsg(db.handle());
  const std::filesystem::path path = db.path();
  std::string cause;
  switch (classify_open_failure(path, code)) {
    case OpenFailure::read_only_location:
      cause = fmt::format(
          "a read-only location: this process may not write {} or its folder {}, which SQLite "
          "needs for its journal even to read a store in WAL mode; the store itself is not "
          "damaged; run as a user who may write there, or copy the store (with any -wal file) "
          "to a writable folder",
          path.string(), folder_of(path).string());
      break;
    case OpenFailure::disk_full:
      cause = fmt::format(
          "the disk holding {} is full; the store itself is not damaged; free some space and "
          "run the same command again",
          folder_of(path).string());
      break;
    case OpenFailure::io_error:
      cause = "an I/O error of the device or file system, not a sign that the store is damaged";
      break;
    case OpenFailure::not_a_store_file:
      cause = "it is corrupt, truncated or another kind of file";
      break;
  }
  throw_store_error(db.path(), fmt::format("{} ({}, SQLite code {}): {}; it was left untouched",
                                           what, message, code, cause));
}

void require_regular_or_missing(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return;
  throw_store_error(path.string(),
                    std::filesystem::is_directory(status)
                        ? "is a folder, not a store file (name a file in it, e.g. results.sqlite)"
                        : "is not a regular file (a device, pipe or socket), so not a store");
}

}  // namespace sandpile::store
