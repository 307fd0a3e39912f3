// Why a store could not be opened, named by its cause: a good store in a folder the user may
// not write, or on a full disk, was once reported as "corrupt, truncated or another kind of
// file", and a user could have deleted it for that. "Corrupt" is kept for a file SQLite cannot
// read as a database at all.
#pragma once

#include <filesystem>
#include <string>

namespace sandpile::store {

class SqliteDb;

enum class OpenFailure {
  read_only_location,  // SQLITE_READONLY*, or CANTOPEN where the file or its folder is not writable
  disk_full,           // SQLITE_FULL, or an I/O error on a file system with no space left
  io_error,            // another SQLITE_IOERR: the device, not the file's content
  not_a_store_file,    // SQLITE_NOTADB, SQLITE_CORRUPT, or anything else unreadable
};

// Classifies SQLite's extended result code `code` for the file at `path`.
OpenFailure classify_open_failure(const std::filesystem::path& path, int code);

// "<path>: <what> (<sqlite message>): <cause and what to do>; it was left untouched", as a
// StoreError, from the connection's last error.
[[noreturn]] void throw_open_failure(const SqliteDb& db, const std::string& what);

// Refuses, before SQLite sees it, a path that exists but is a folder, a device or a pipe:
// `--db DIR` once read as "disk I/O error", /dev/zero as a 2 GB read.
void require_regular_or_missing(const std::filesystem::path& path);

}  // namespace sandpile::store
