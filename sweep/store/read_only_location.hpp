// How to open a store read-only where we may not write. SQLite reads a WAL-mode file through
// its "-shm" index, which it must create beside the file when it is missing, so mode=ro alone
// fails in a directory the user cannot write ("attempt to write a readonly database"). When no
// write-ahead log holds commits, the file alone is the whole database and immutable=1 reads it
// without any side file; that is the case after the last writer closed it cleanly.
#pragma once

#include <filesystem>
#include <string>

namespace sandpile::store {

enum class ReadAccess {
  shared,     // mode=ro: SQLite may create the -shm index; sees a writer's commits as they come
  immutable,  // mode=ro&immutable=1: no side files, no locks; the file is read as it is
};

// Decides for an existing file (StoreError when it cannot be read at all): immutable exactly
// when the file is in WAL mode, its directory is not writable by this process, there is no
// "-shm" file, and the "-wal" file is missing or empty. Throws StoreError naming the file and
// what to do when a non-empty "-wal" sits in a directory we cannot write (its commits could
// only be read through a "-shm" we cannot create).
ReadAccess read_access(const std::filesystem::path& path);

// A file: URI for sqlite3_open_v2 or ATTACH (path percent-encoded), with mode=ro and, for
// ReadAccess::immutable, immutable=1.
std::string read_only_uri(const std::filesystem::path& path, ReadAccess access);

}  // namespace sandpile::store
