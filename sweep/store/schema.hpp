// What makes a file a sandpile result store: its application_id, its schema version, the
// tables and views of that version, and the rules for accepting, migrating or refusing a file.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "sweep/store/sqlite_db.hpp"

namespace sandpile::store {

// PRAGMA application_id: ASCII "SNDP", big-endian as SQLite stores it in the header.
inline constexpr std::int32_t application_id = 0x534E4450;
// PRAGMA user_version of files this build writes.
inline constexpr std::int64_t schema_version = 2;

// What a file says about itself, read without writing anything.
struct FileIdentity {
  std::int64_t application_id = 0;
  std::int64_t user_version = 0;
  std::int64_t schema_objects = 0;  // rows of sqlite_master: tables, indexes, views, triggers
};

enum class Acceptance {
  empty,    // a new or empty database: version 0, to be migrated from scratch
  older,    // a sandpile store of an older schema: to be migrated
  current,  // ready as it is
};

// Reads the pragmas and sqlite_master; a random-bytes or truncated file fails here.
FileIdentity read_identity(SqliteDb& db);
// Throws StoreError naming the file unless it is empty or a store this build understands.
Acceptance accept_identity(const FileIdentity& identity, std::string_view path);
// PRAGMA quick_check; throws StoreError with the first problems it reports.
void check_integrity(SqliteDb& db);

// One schema step: upgrades a file of version to_version - 1 to to_version.
struct Migration {
  std::int64_t to_version;
  std::string_view description;
  void (*apply)(SqliteDb& db);
};
// The steps of this build, in order: migrations()[i] upgrades version i to i + 1, so an empty
// file (version 0) goes through all of them and there is one way a schema comes to exist.
std::span<const Migration> migrations();
// Applies the steps after from_version, each followed by its user_version, inside the caller's
// transaction (so a failing step leaves the file as it was).
void apply_migrations(SqliteDb& db, std::int64_t from_version, std::span<const Migration> steps);

struct OpenOptions {
  std::chrono::milliseconds busy_timeout{30'000};
  bool quick_check = true;  // on every existing file; costs one read of the file
};

// The writer connection: accepts, checks and migrates the file before writing anything to it,
// creates it when missing, then switches to WAL with foreign keys on.
SqliteDb open_store(const std::filesystem::path& path, const OpenOptions& options = {});
// A read-only connection to an existing store of this or an older version; never migrates.
SqliteDb open_store_read_only(const std::filesystem::path& path, const OpenOptions& options = {});

}  // namespace sandpile::store
