// The store's data beside the run lifecycle: checkpoints, snapshots, analyses, and the
// read-backs (run lists, status counts, drop records, results).
#include <fmt/format.h>

#include "sweep/store/drop_table.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

void ResultStore::save_checkpoint(std::string_view run_id, std::string_view owner,
                                  std::int64_t drop, std::span<const std::byte> state,
                                  Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  ReusedStatement lease =
      db_.reuse("SELECT 1 FROM runs WHERE id = ?1 AND status = 'running' AND lease_owner = ?2");
  lease->bind_all(run_id, owner);
  if (!lease->step()) {
    throw LeaseLost(fmt::format("{}: cannot checkpoint run {}: {} does not hold its lease",
                                db_.path(), run_id, owner));
  }
  db_.reuse(
         "INSERT INTO checkpoints (run_id, \"drop\", state, created) VALUES (?1, ?2, ?3, ?4) "
         "ON CONFLICT (run_id) DO UPDATE SET \"drop\" = excluded.\"drop\", "
         "state = excluded.state, created = excluded.created")
      ->bind_all(run_id, drop, state, iso_utc(now))
      .run();
  transaction.commit();
}

std::optional<Checkpoint> ResultStore::load_checkpoint(std::string_view run_id) {
  std::lock_guard lock(mutex_);
  ReusedStatement select = db_.reuse("SELECT \"drop\", state FROM checkpoints WHERE run_id = ?1");
  select->bind_all(run_id);
  if (!select->step()) return std::nullopt;
  return Checkpoint{select->column_int(0), select->column_blob(1)};
}

void ResultStore::save_snapshot(std::string_view run_id, const PileSnapshot& snapshot,
                                Clock::time_point now) {
  const std::vector<std::byte> blob = encode_snapshot(snapshot);
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.reuse(
         "INSERT OR REPLACE INTO snapshots (run_id, \"drop\", state, created) "
         "VALUES (?1, ?2, ?3, ?4)")
      ->bind_all(run_id, snapshot.drop, std::span<const std::byte>(blob), iso_utc(now))
      .run();
  transaction.commit();
}

std::optional<PileSnapshot> ResultStore::load_snapshot(std::string_view run_id, std::int64_t drop) {
  std::lock_guard lock(mutex_);
  Statement select = db_.prepare("SELECT state FROM snapshots WHERE run_id = ?1 AND \"drop\" = ?2");
  select.bind_all(run_id, drop);
  if (!select.step()) return std::nullopt;
  try {
    return decode_snapshot(select.column_blob(0));
  } catch (const StoreError& error) {
    throw_store_error(db_.path(),
                      fmt::format("snapshot of run {} at drop {}: {}", run_id, drop, error.what()));
  }
}

std::vector<std::int64_t> ResultStore::snapshot_drops(std::string_view run_id) {
  std::lock_guard lock(mutex_);
  Statement select =
      db_.prepare("SELECT \"drop\" FROM snapshots WHERE run_id = ?1 ORDER BY \"drop\"");
  select.bind_all(run_id);
  std::vector<std::int64_t> drops;
  while (select.step()) drops.push_back(select.column_int(0));
  return drops;
}

void ResultStore::save_analysis(const AnalysisRecord& record, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.prepare(
         "INSERT OR REPLACE INTO analyses (key, analysis, options_json, run_ids_json, "
         "result_json, created) VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
      .bind_all(record.key, record.analysis, record.options_json, record.run_ids_json,
                record.result_json, iso_utc(now))
      .run();
  transaction.commit();
}

std::optional<AnalysisRecord> ResultStore::load_analysis(std::string_view key) {
  std::lock_guard lock(mutex_);
  Statement select = db_.prepare(
      "SELECT key, analysis, options_json, run_ids_json, result_json FROM analyses "
      "WHERE key = ?1");
  select.bind_all(key);
  if (!select.step()) return std::nullopt;
  return AnalysisRecord{select.column_text(0), select.column_text(1), select.column_text(2),
                        select.column_text(3), select.column_text(4)};
}

std::vector<RunInfo> ResultStore::list_runs(std::string_view study) {
  std::lock_guard lock(mutex_);
  Statement select = db_.prepare(
      "SELECT r.id, r.status, r.seed, r.attempts, r.error, r.lease_owner, r.wall_s "
      "FROM study_runs sr JOIN runs r ON r.id = sr.run_id WHERE sr.study = ?1 "
      "ORDER BY sr.position, r.id");
  select.bind_all(study);
  std::vector<RunInfo> runs;
  while (select.step()) {
    RunInfo info;
    info.id = select.column_text(0);
    info.status = parse_run_status(select.column_text(1));
    info.seed = select.column_int(2);
    info.attempts = select.column_int(3);
    info.error = select.column_optional_text(4);
    info.lease_owner = select.column_optional_text(5);
    if (!select.column_is_null(6)) info.wall_s = select.column_double(6);
    runs.push_back(std::move(info));
  }
  return runs;
}

StatusCounts ResultStore::count_by_status(std::string_view study) {
  std::lock_guard lock(mutex_);
  Statement select = db_.prepare(
      study.empty()
          ? std::string_view("SELECT status, count(*) FROM runs GROUP BY status")
          : std::string_view("SELECT r.status, count(*) FROM study_runs sr JOIN runs r "
                             "ON r.id = sr.run_id WHERE sr.study = ?1 GROUP BY r.status"));
  if (!study.empty()) select.bind_all(study);
  StatusCounts counts;
  while (select.step()) {
    const std::int64_t n = select.column_int(1);
    switch (parse_run_status(select.column_text(0))) {
      case RunStatus::pending:
        counts.pending = n;
        break;
      case RunStatus::running:
        counts.running = n;
        break;
      case RunStatus::done:
        counts.done = n;
        break;
      case RunStatus::failed:
        counts.failed = n;
        break;
    }
  }
  return counts;
}

std::vector<DropRecord> ResultStore::load_drops(std::string_view run_id) {
  std::lock_guard lock(mutex_);
  Statement select = db_.prepare(
      fmt::format("SELECT {} FROM drops WHERE run_id = ?1 ORDER BY \"drop\"", drop_column_list()));
  select.bind_all(run_id);
  std::vector<DropRecord> drops;
  while (select.step()) drops.push_back(read_drop(select, 0));
  return drops;
}

std::vector<RunScalar> ResultStore::load_results(std::string_view run_id) {
  std::lock_guard lock(mutex_);
  Statement select =
      db_.prepare("SELECT name, value, unit FROM results WHERE run_id = ?1 ORDER BY name");
  select.bind_all(run_id);
  std::vector<RunScalar> results;
  while (select.step()) {
    results.push_back({select.column_text(0), select.column_double(1), select.column_text(2)});
  }
  return results;
}

}  // namespace sandpile::store
