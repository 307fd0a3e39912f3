#include "sweep/store/read_only_location.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <fstream>

#include "sweep/store/sqlite_db.hpp"

namespace sandpile::store {

namespace {

// Byte 18 of the database header, the file format write version: 2 means WAL (SQLite's
// "Database File Format", section 1.3.3). A file too short to have one is left to SQLite.
bool in_wal_mode(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 19> header{};
  if (!file.read(header.data(), header.size())) return false;
  return header[18] == 2;
}

bool directory_writable(const std::filesystem::path& path) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  return ::access(parent.c_str(), W_OK) == 0;
}

std::uintmax_t size_or_zero(const std::filesystem::path& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  return error ? 0 : size;
}

}  // namespace

ReadAccess read_access(const std::filesystem::path& path) {
  if (!in_wal_mode(path) || directory_writable(path)) return ReadAccess::shared;
  const std::filesystem::path wal = path.string() + "-wal", shm = path.string() + "-shm";
  // An existing -shm is opened read-only by SQLite (3.22 and later) together with the -wal.
  if (std::filesystem::exists(shm)) return ReadAccess::shared;
  if (size_or_zero(wal) == 0) return ReadAccess::immutable;
  throw_store_error(
      path.string(),
      fmt::format("its write-ahead log {} holds commits not yet in the file, and this directory is "
                  "not writable, so SQLite cannot create the index {} it needs to read them; "
                  "someone with write access can fold the log in (sqlite3 {} 'PRAGMA "
                  "wal_checkpoint(TRUNCATE)'), or copy both files to a writable directory; "
                  "nothing was changed",
                  wal.string(), shm.string(), path.string()));
}

std::string read_only_uri(const std::filesystem::path& path, ReadAccess access) {
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(path).string()) {
    const auto u = static_cast<unsigned char>(c);
    const bool plain = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') ||
                       c == '/' || c == '.' || c == '-' || c == '_';
    uri += plain ? std::string(1, c) : fmt::format("%{:02X}", u);
  }
  return uri + (access == ReadAccess::immutable ? "?mode=ro&immutable=1" : "?mode=ro");
}

}  // namespace sandpile::store
