// Shard merge through ATTACH: each shard is attached read-only and folded into the output
// with INSERT ... SELECT, so rows never pass through C++.
#include "sweep/store/merge.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>
#include <string>
#include <vector>

#include "sweep/store/drop_table.hpp"
#include "sweep/store/read_only_location.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

// Drop columns that measure the machine, not the pile: two honest runs of the same run differ
// in them, so they do not count as a conflict.
constexpr std::string_view wall_clock_columns[] = {"wall_s"};

constexpr bool is_drop_column(std::string_view name) {
  for (const DropColumn& column : drop_columns) {
    if (column.name == name) return true;
  }
  return false;
}
static_assert(is_drop_column(wall_clock_columns[0]), "update wall_clock_columns with DropRecord");

constexpr bool is_wall_clock(std::string_view name) {
  for (const std::string_view column : wall_clock_columns) {
    if (column == name) return true;
  }
  return false;
}

class Attachment {
 public:
  Attachment(SqliteDb& db, const std::filesystem::path& shard) : db_(db) {
    // A URI, so the shard opens read-only (and immutable in a directory we cannot write).
    db_.prepare("ATTACH DATABASE ?1 AS shard")
        .bind_all(read_only_uri(shard, read_access(shard)))
        .run();
  }
  Attachment(const Attachment&) = delete;
  Attachment& operator=(const Attachment&) = delete;
  ~Attachment() {
    try {
      db_.exec("DETACH DATABASE shard");
    } catch (const StoreError&) {
      // Closing the connection detaches it too.
    }
  }

 private:
  SqliteDb& db_;
};

// The shard's drop columns in drop_columns order; NULL for those an older shard lacks.
std::string shard_drop_select(SqliteDb& db, bool skip_wall_clock) {
  std::set<std::string> present;
  Statement info = db.prepare("SELECT name FROM pragma_table_info('drops', 'shard')");
  while (info.step()) present.insert(info.column_text(0));
  std::vector<std::string> columns;
  for (const DropColumn& column : drop_columns) {
    if (skip_wall_clock && is_wall_clock(column.name)) continue;
    columns.push_back(present.contains(std::string(column.name))
                          ? fmt::format("\"{}\"", column.name)
                          : fmt::format("NULL AS \"{}\"", column.name));
  }
  return fmt::format("{}", fmt::join(columns, ", "));
}

std::string main_drop_select() {
  std::vector<std::string> columns;
  for (const DropColumn& column : drop_columns) {
    if (!is_wall_clock(column.name)) columns.push_back(fmt::format("\"{}\"", column.name));
  }
  return fmt::format("{}", fmt::join(columns, ", "));
}

// "EXISTS (A EXCEPT B) OR EXISTS (B EXCEPT A)" for the rows of run s.id in one table.
std::string differs(std::string_view table, std::string_view shard_columns,
                    std::string_view main_columns) {
  const std::string in_shard =
      fmt::format("SELECT {} FROM shard.{} WHERE run_id = s.id", shard_columns, table);
  const std::string in_main =
      fmt::format("SELECT {} FROM main.{} WHERE run_id = s.id", main_columns, table);
  return fmt::format("EXISTS ({0} EXCEPT {1}) OR EXISTS ({1} EXCEPT {0})", in_shard, in_main);
}

void refuse_conflicts(SqliteDb& db, const std::filesystem::path& shard) {
  const std::string sql = fmt::format(
      "SELECT s.id FROM shard.runs s JOIN main.runs m ON m.id = s.id "
      "WHERE s.status = 'done' AND m.status = 'done' AND ({} OR {} OR {}) ORDER BY s.id LIMIT 5",
      differs("drops", shard_drop_select(db, true), main_drop_select()),
      differs("results", "name, value, unit", "name, value, unit"),
      differs("snapshots", "\"drop\", state", "\"drop\", state"));
  Statement conflicts = db.prepare(sql);
  std::vector<std::string> ids;
  while (conflicts.step()) ids.push_back(conflicts.column_text(0));
  if (!ids.empty()) {
    throw_store_error(db.path(), fmt::format("not merging {}: run(s) {} are done in both files "
                                             "with different drops, results or snapshots",
                                             shard.string(), fmt::join(ids, ", ")));
  }
}

std::int64_t run_counted(SqliteDb& db, std::string_view sql) {
  db.exec(sql);
  return db.changes();
}

// Shards of one study list the same run at each position; another run there means another
// version of the study under the same name, which a merge must not mix in.
void refuse_other_versions(SqliteDb& db, const std::filesystem::path& shard) {
  Statement other = db.prepare(
      "SELECT s.study, s.position, s.run_id, m.run_id FROM shard.study_runs s JOIN "
      "main.study_runs m ON m.study = s.study AND m.position = s.position "
      "WHERE m.run_id != s.run_id ORDER BY s.study, s.position LIMIT 1");
  if (!other.step()) return;
  throw_store_error(db.path(),
                    fmt::format("not merging {}: its study '{}' has run {} at position {} where "
                                "this file has run {}, another version of the study under the "
                                "same name; nothing of it was merged (sandpile forget one of "
                                "them, or run the other version under a new name)",
                                shard.string(), other.column_text(0), other.column_text(2),
                                other.column_int(1), other.column_text(3)));
}

void merge_one(SqliteDb& db, const std::filesystem::path& shard, MergeStats& stats) {
  const Attachment attachment(db, shard);
  Transaction transaction(db);
  refuse_other_versions(db, shard);
  refuse_conflicts(db, shard);
  constexpr std::string_view rank = "CASE {0} WHEN 'done' THEN 2 WHEN 'failed' THEN 1 ELSE 0 END";
  db.exec(fmt::format(
      "CREATE TEMP TABLE merge_take AS SELECT s.id, s.status FROM shard.runs s "
      "LEFT JOIN main.runs m ON m.id = s.id WHERE s.status IN ('done', 'failed') AND "
      "(m.id IS NULL OR {} > {})",
      fmt::format(fmt::runtime(rank), "s.status"), fmt::format(fmt::runtime(rank), "m.status")));
  db.exec("INSERT OR IGNORE INTO main.studies SELECT name, study_text, created FROM shard.studies");
  constexpr std::string_view run_fields =
      "attempts, error, started, finished, wall_s, host, code_version";
  stats.runs_added += run_counted(
      db, fmt::format("INSERT INTO main.runs (id, study, params_json, seed, model, l_over_r, "
                      "grains, spread, platform_length_m, status, {0}) "
                      "SELECT id, study, params_json, seed, model, l_over_r, grains, spread, "
                      "platform_length_m, CASE status WHEN 'running' THEN 'pending' ELSE status "
                      "END, {0} FROM shard.runs WHERE id NOT IN (SELECT id FROM main.runs)",
                      run_fields));
  db.exec(
      fmt::format("UPDATE main.runs SET (status, {0}, lease_owner, lease_expires) = "
                  "(SELECT s.status, {0}, NULL, NULL FROM shard.runs s WHERE s.id = runs.id) "
                  "WHERE id IN (SELECT id FROM temp.merge_take)",
                  run_fields));
  const std::string done = "SELECT id FROM temp.merge_take WHERE status = 'done'";
  for (const char* table : {"drops", "results", "snapshots", "checkpoints"}) {
    db.exec(fmt::format("DELETE FROM main.{} WHERE run_id IN ({})", table, done));
  }
  db.exec(
      fmt::format("INSERT INTO main.drops (run_id, {}) SELECT run_id, {} FROM shard.drops "
                  "WHERE run_id IN ({})",
                  drop_column_list(), shard_drop_select(db, false), done));
  db.exec(
      fmt::format("INSERT INTO main.results SELECT run_id, name, value, unit "
                  "FROM shard.results WHERE run_id IN ({})",
                  done));
  db.exec(
      fmt::format("INSERT INTO main.snapshots SELECT run_id, \"drop\", state, created "
                  "FROM shard.snapshots WHERE run_id IN ({})",
                  done));
  // A run still to do resumes from whichever file got further, with the snapshots taken
  // before that checkpoint (they would not be taken again).
  db.exec(
      "INSERT INTO main.checkpoints (run_id, \"drop\", state, created) "
      "SELECT c.run_id, c.\"drop\", c.state, c.created FROM shard.checkpoints c "
      "JOIN main.runs m ON m.id = c.run_id WHERE m.status IN ('pending', 'running') AND "
      "c.\"drop\" > coalesce((SELECT k.\"drop\" FROM main.checkpoints k "
      "WHERE k.run_id = c.run_id), -1) "
      "ON CONFLICT (run_id) DO UPDATE SET \"drop\" = excluded.\"drop\", state = excluded.state, "
      "created = excluded.created");
  db.exec(
      "INSERT OR IGNORE INTO main.snapshots SELECT s.run_id, s.\"drop\", s.state, s.created "
      "FROM shard.snapshots s JOIN main.runs m ON m.id = s.run_id "
      "WHERE m.status IN ('pending', 'running')");
  db.exec(
      "INSERT OR IGNORE INTO main.study_runs SELECT study, run_id, position "
      "FROM shard.study_runs");
  db.exec(
      "INSERT OR IGNORE INTO main.analyses SELECT key, analysis, options_json, "
      "run_ids_json, result_json, created FROM shard.analyses");
  {
    Statement taken = db.prepare(
        "SELECT count(*) FILTER (WHERE status = 'done'), "
        "count(*) FILTER (WHERE status = 'failed') FROM temp.merge_take");
    taken.step();
    stats.runs_finished += taken.column_int(0);
    stats.runs_failed += taken.column_int(1);
  }  // finalised, or the table below stays locked
  db.exec("DROP TABLE temp.merge_take");
  transaction.commit();
}

}  // namespace

MergeStats merge_shards(const std::filesystem::path& output,
                        std::span<const std::filesystem::path> shards, const OpenOptions& options) {
  for (const std::filesystem::path& shard : shards) {
    std::error_code ignored;
    if (std::filesystem::equivalent(output, shard, ignored)) {
      throw_store_error(output.string(),
                        fmt::format("cannot merge a file into itself ({})", shard.string()));
    }
    SqliteDb check = open_store_read_only(shard, options);
    const std::int64_t version = read_identity(check).user_version;
    if (version != schema_version) {
      throw_store_error(shard.string(),
                        fmt::format("has schema version {}, merge needs version {}: open it "
                                    "once with this build (e.g. sandpile status) to migrate it",
                                    version, schema_version));
    }
  }
  SqliteDb db = open_store(output, options);
  MergeStats stats;
  for (const std::filesystem::path& shard : shards) {
    merge_one(db, shard, stats);
    ++stats.shards;
  }
  return stats;
}

}  // namespace sandpile::store
