// The version-1 schema, the migration list and the open-time checks that refuse foreign,
// newer and corrupt files before a single byte of them is written.
#include "sweep/store/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sqlite3.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "sweep/store/drop_table.hpp"
#include "sweep/store/open_failure.hpp"
#include "sweep/store/read_interrupt.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

// Timestamps are ISO-8601 UTC text; lease_expires is Unix seconds so claims compare numbers.
constexpr std::string_view schema_v1_tables = R"sql(
CREATE TABLE studies (
  name TEXT PRIMARY KEY NOT NULL,
  study_text TEXT NOT NULL,
  created TEXT NOT NULL
);
CREATE TABLE runs (
  id TEXT PRIMARY KEY NOT NULL,
  study TEXT NOT NULL REFERENCES studies(name),
  params_json TEXT NOT NULL CHECK (json_valid(params_json)),
  seed INTEGER NOT NULL,
  model TEXT NOT NULL,
  l_over_r REAL NOT NULL,
  grains INTEGER NOT NULL,
  spread REAL NOT NULL,
  platform_length_m REAL,
  status TEXT NOT NULL DEFAULT 'pending'
    CHECK (status IN ('pending', 'running', 'done', 'failed')),
  attempts INTEGER NOT NULL DEFAULT 0,
  error TEXT,
  started TEXT,
  finished TEXT,
  wall_s REAL,
  host TEXT,
  code_version TEXT,
  lease_owner TEXT,
  lease_expires REAL
);
CREATE INDEX runs_by_status ON runs(status);
CREATE TABLE study_runs (
  study TEXT NOT NULL REFERENCES studies(name),
  run_id TEXT NOT NULL REFERENCES runs(id),
  position INTEGER NOT NULL,
  PRIMARY KEY (study, run_id)
) WITHOUT ROWID;
CREATE INDEX study_runs_by_run ON study_runs(run_id);
CREATE TABLE results (
  run_id TEXT NOT NULL REFERENCES runs(id),
  name TEXT NOT NULL,
  value REAL,
  unit TEXT NOT NULL,
  PRIMARY KEY (run_id, name)
) WITHOUT ROWID;
CREATE TABLE checkpoints (
  run_id TEXT PRIMARY KEY NOT NULL REFERENCES runs(id),
  "drop" INTEGER NOT NULL,
  state BLOB NOT NULL,
  created TEXT NOT NULL
);
CREATE TABLE snapshots (
  run_id TEXT NOT NULL REFERENCES runs(id),
  "drop" INTEGER NOT NULL,
  state BLOB NOT NULL,
  created TEXT NOT NULL,
  PRIMARY KEY (run_id, "drop")
);
CREATE TABLE analyses (
  key TEXT PRIMARY KEY NOT NULL,
  analysis TEXT NOT NULL,
  options_json TEXT NOT NULL CHECK (json_valid(options_json)),
  run_ids_json TEXT NOT NULL CHECK (json_valid(run_ids_json)),
  result_json TEXT NOT NULL CHECK (json_valid(result_json)),
  created TEXT NOT NULL
);
)sql";

// The standard error is two-pass (deviations from the group mean) to avoid the cancellation
// of sum(x^2) - n*mean^2 for slopes that vary little around 20-30 degrees.
constexpr std::string_view schema_v1_views = R"sql(
CREATE VIEW run_summary AS
SELECT r.id AS run_id, r.study, r.model, r.l_over_r, r.grains, r.spread, r.platform_length_m,
       r.seed, r.status, r.attempts, r.wall_s, r.host, r.finished,
       (SELECT count(*) FROM drops d WHERE d.run_id = r.id) AS drops,
       (SELECT s.value FROM results s
         WHERE s.run_id = r.id AND s.name = 'slope_mean_deg') AS slope_mean_deg,
       r.error
FROM runs r;
CREATE VIEW study_progress AS
SELECT sr.study, count(*) AS runs,
       sum(r.status = 'pending') AS pending, sum(r.status = 'running') AS running,
       sum(r.status = 'done') AS done, sum(r.status = 'failed') AS failed,
       sum(r.wall_s) AS wall_s
FROM study_runs sr JOIN runs r ON r.id = sr.run_id
GROUP BY sr.study;
CREATE VIEW mean_slope_by_l_over_r AS
WITH per_run AS (
  SELECT sr.study, r.model, r.grains, r.l_over_r, s.value
  FROM study_runs sr
  JOIN runs r ON r.id = sr.run_id
  JOIN results s ON s.run_id = r.id AND s.name = 'slope_mean_deg'
  WHERE r.status = 'done' AND s.value IS NOT NULL),
groups AS (
  SELECT study, model, grains, l_over_r, count(*) AS n, avg(value) AS mean
  FROM per_run GROUP BY study, model, grains, l_over_r)
SELECT g.study, g.model, g.grains, g.l_over_r, g.n AS runs, g.mean AS slope_mean_deg,
       CASE WHEN g.n > 1
            THEN sqrt(sum((p.value - g.mean) * (p.value - g.mean)) / (g.n - 1) / g.n)
       END AS slope_stderr_deg
FROM groups g JOIN per_run p USING (study, model, grains, l_over_r)
GROUP BY g.study, g.model, g.grains, g.l_over_r
ORDER BY g.study, g.model, g.grains, g.l_over_r;
)sql";

void create_schema_v1(SqliteDb& db) {
  db.exec(fmt::format("PRAGMA application_id = {}", application_id));
  db.exec(schema_v1_tables);
  db.exec(create_drops_table_sql());
  db.exec(schema_v1_views);
}

// Claims walk a study's runs in position order from the last claimed one; without this index
// every claim read and sorted the whole study, quadratic in its size.
void add_position_index(SqliteDb& db) {
  db.exec("CREATE INDEX study_runs_by_position ON study_runs(study, position)");
}

constexpr std::array<Migration, 2> migration_list{{
    {1, "create the version-1 tables and views", &create_schema_v1},
    {2, "index study_runs by (study, position) for claims", &add_position_index},
}};

std::string describe_application_id(std::int64_t id) {
  const auto value = static_cast<std::uint32_t>(id);
  std::string ascii;
  for (int shift = 24; shift >= 0; shift -= 8) {
    const auto c = static_cast<char>((value >> shift) & 0xFFu);
    if (c < 0x20 || c > 0x7E) return fmt::format("0x{:08X}", value);
    ascii += c;
  }
  return fmt::format("0x{:08X} (\"{}\")", value, ascii);
}

std::int64_t single_integer(SqliteDb& db, std::string_view sql) {
  Statement statement = db.prepare(sql);
  if (!statement.step()) throw_store_error(db.path(), fmt::format("\"{}\" returned no row", sql));
  return statement.column_int(0);
}

// The tables and views every schema version since 1 has. A store missing one (dropped by
// hand, or an interrupted copy) is refused at open by name, not met later as a raw "no such
// table" in the middle of a run.
constexpr std::array<std::pair<std::string_view, std::string_view>, 11> required_objects{{
    {"table", "studies"},
    {"table", "runs"},
    {"table", "study_runs"},
    {"table", "results"},
    {"table", "checkpoints"},
    {"table", "snapshots"},
    {"table", "analyses"},
    {"table", "drops"},
    {"view", "run_summary"},
    {"view", "study_progress"},
    {"view", "mean_slope_by_l_over_r"},
}};

void check_required_objects(SqliteDb& db) {
  Statement present = db.prepare("SELECT 1 FROM sqlite_master WHERE type = ?1 AND name = ?2");
  for (const auto& [type, name] : required_objects) {
    present.reset();
    present.bind_all(type, name);
    if (!present.step())
      throw_store_error(db.path(),
                        fmt::format("is a sandpile result store without its {} \"{}\" (every "
                                    "store since schema version 1 has it): it was altered outside "
                                    "sandpile or only partly copied; it was left untouched; "
                                    "restore it from a copy or merge its shards again",
                                    type, name));
  }
}

// Shared by both open functions: identity checks and (optionally) the integrity check.
Acceptance inspect(SqliteDb& db, const OpenOptions& options) {
  const Acceptance acceptance = accept_identity(read_identity(db), db.path());
  if (acceptance != Acceptance::empty) check_required_objects(db);
  if (acceptance != Acceptance::empty && options.quick_check) check_integrity(db);
  return acceptance;
}

}  // namespace

FileIdentity read_identity(SqliteDb& db) {
  try {
    FileIdentity identity;
    identity.application_id = single_integer(db, "PRAGMA application_id");
    identity.user_version = single_integer(db, "PRAGMA user_version");
    identity.schema_objects = single_integer(db, "SELECT count(*) FROM sqlite_master");
    return identity;
  } catch (const StoreError&) {
    throw_open_failure(db, "cannot be read as an SQLite database");
  }
}

Acceptance accept_identity(const FileIdentity& identity, std::string_view path) {
  if (identity.application_id == 0) {
    if (identity.schema_objects == 0 && identity.user_version == 0) return Acceptance::empty;
    if (identity.schema_objects == 0) {
      throw_store_error(path, fmt::format("not a sandpile result store: it has user_version {} "
                                          "but no sandpile application_id; it was left untouched",
                                          identity.user_version));
    }
    throw_store_error(path, fmt::format("not a sandpile result store: it holds {} tables, indexes "
                                        "or views of another application and no sandpile "
                                        "application_id; it was left untouched",
                                        identity.schema_objects));
  }
  if (identity.application_id != application_id) {
    throw_store_error(path, fmt::format("not a sandpile result store: its application_id is {}, "
                                        "sandpile's is {}; it was left untouched",
                                        describe_application_id(identity.application_id),
                                        describe_application_id(application_id)));
  }
  if (identity.user_version > schema_version) {
    throw_store_error(path, fmt::format("written by a newer sandpile (schema version {}; this "
                                        "build reads versions up to {}); it was left untouched",
                                        identity.user_version, schema_version));
  }
  if (identity.user_version < 1) {
    throw_store_error(path, fmt::format("carries sandpile's application_id but schema version {}, "
                                        "which no sandpile wrote; it was left untouched",
                                        identity.user_version));
  }
  return identity.user_version == schema_version ? Acceptance::current : Acceptance::older;
}

void check_integrity(SqliteDb& db) {
  std::vector<std::string> problems;
  try {
    Statement check = db.prepare("PRAGMA quick_check(5)");
    while (check.step()) {
      std::string line = check.column_text(0);
      if (line != "ok") problems.push_back(std::move(line));
    }
  } catch (const StoreError&) {
    problems.emplace_back(sqlite3_errmsg(db.handle()));
  }
  if (!problems.empty()) {
    throw_store_error(db.path(), fmt::format("is corrupt (PRAGMA quick_check: {}); it was left "
                                             "untouched; restore it from a copy or merge its "
                                             "shards again",
                                             fmt::join(problems, "; ")));
  }
}

std::span<const Migration> migrations() {
  return migration_list;
}

void apply_migrations(SqliteDb& db, std::int64_t from_version, std::span<const Migration> steps) {
  for (const Migration& step : steps) {
    if (step.to_version <= from_version) continue;
    try {
      step.apply(db);
    } catch (const StoreError& error) {
      throw_store_error(db.path(), fmt::format("migrating to schema version {} ({}) failed: {}",
                                               step.to_version, step.description, error.what()));
    }
    db.exec(fmt::format("PRAGMA user_version = {}", step.to_version));
  }
}

SqliteDb open_store(const std::filesystem::path& path, const OpenOptions& options) {
  SqliteDb db(path, OpenMode::read_write_create);
  db.set_busy_timeout(options.busy_timeout);
  // A first look outside any transaction, so a non-database fails with its own message
  // rather than as a failed BEGIN.
  inspect(db, OpenOptions{options.busy_timeout, false});
  try {
    {
      // Again under the write lock: another process may have created the schema meanwhile.
      // BEGIN IMMEDIATE itself writes nothing, so a refusal here still leaves the file as it was.
      Transaction transaction(db);
      const FileIdentity identity = read_identity(db);
      const Acceptance acceptance = accept_identity(identity, db.path());
      if (acceptance != Acceptance::empty) check_required_objects(db);
      if (acceptance != Acceptance::empty && options.quick_check) check_integrity(db);
      if (acceptance != Acceptance::current) {
        apply_migrations(db, identity.user_version, migrations());
      }
      sync_drop_columns(db);
      transaction.commit();
    }
    db.enable_wal();
    db.exec("PRAGMA foreign_keys = ON");
  } catch (const StoreError&) {
    // A refusal of the file's content keeps its own message; a write that the location or the
    // disk would not take is named as such.
    const int code = sqlite3_extended_errcode(db.handle()) & 0xFF;
    if (code == SQLITE_READONLY || code == SQLITE_FULL || code == SQLITE_IOERR ||
        code == SQLITE_CANTOPEN)
      throw_open_failure(db, "cannot be opened for writing");
    throw;
  }
  return db;
}

SqliteDb open_store_read_only(const std::filesystem::path& path, const OpenOptions& options) {
  SqliteDb db(path, OpenMode::read_only);
  make_interruptible(db.handle());  // Ctrl-C stops a long read (read_interrupt.hpp)
  db.set_busy_timeout(options.busy_timeout);
  if (inspect(db, options) == Acceptance::empty) {
    throw_store_error(db.path(), "is an empty database, not a sandpile result store");
  }
  return db;
}

}  // namespace sandpile::store
