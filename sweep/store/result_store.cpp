// Run lifecycle in the store: registration, leases, finishing and failing. Each public call is
// one BEGIN IMMEDIATE transaction, so concurrent processes see a run either before or after.
#include "sweep/store/result_store.hpp"

#include <fmt/format.h>

#include "sweep/store/drop_table.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

// Throws unless the run is running under this owner: a worker whose lease expired and was
// taken over must not write over the new owner's work.
void require_lease(SqliteDb& db, std::string_view run_id, std::string_view owner,
                   std::string_view action) {
  ReusedStatement lease = db.reuse("SELECT status, lease_owner FROM runs WHERE id = ?1");
  lease->bind_all(run_id);
  if (!lease->step()) {
    throw_store_error(db.path(), fmt::format("cannot {} run {}: no such run", action, run_id));
  }
  const std::string status = lease->column_text(0);
  const std::optional<std::string> holder = lease->column_optional_text(1);
  if (status != "running" || holder != owner) {
    throw LeaseLost(fmt::format("{}: cannot {} run {}: it is {} and leased to {}, not {}",
                                db.path(), action, run_id, status, holder.value_or("nobody"),
                                owner));
  }
}

}  // namespace

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::pending:
      return "pending";
    case RunStatus::running:
      return "running";
    case RunStatus::done:
      return "done";
    case RunStatus::failed:
      return "failed";
  }
  return "pending";
}

RunStatus parse_run_status(std::string_view text) {
  for (const RunStatus status :
       {RunStatus::pending, RunStatus::running, RunStatus::done, RunStatus::failed}) {
    if (to_string(status) == text) return status;
  }
  throw StoreError(fmt::format("unknown run status \"{}\"", text));
}

ResultStore::ResultStore(const std::filesystem::path& path, const OpenOptions& options)
    : db_(open_store(path, options)) {}

void ResultStore::register_study(std::string_view name, std::string_view study_text,
                                 std::span<const RunSpec> runs, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.reuse(
         "INSERT INTO studies (name, study_text, created) VALUES (?1, ?2, ?3) "
         "ON CONFLICT (name) DO UPDATE SET study_text = excluded.study_text")
      ->bind_all(name, study_text, iso_utc(now))
      .run();
  ReusedStatement insert_run = db_.reuse(
      "INSERT OR IGNORE INTO runs (id, study, params_json, seed, model, l_over_r, grains, spread, "
      "platform_length_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  ReusedStatement insert_member =
      db_.reuse("INSERT OR IGNORE INTO study_runs (study, run_id, position) VALUES (?1, ?2, ?3)");
  std::int64_t position = 0;
  for (const RunSpec& run : runs) {
    insert_run->bind_all(run.id, name, run.params_json, run.seed, run.model, run.l_over_r,
                         run.grains, run.spread, run.platform_length_m);
    insert_run->run();
    insert_run->reset();
    insert_member->bind_all(name, run.id, position++);
    insert_member->run();
    insert_member->reset();
  }
  transaction.commit();
}

void ResultStore::drop_members(std::string_view study, std::span<const std::string> run_ids) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  ReusedStatement drop = db_.reuse("DELETE FROM study_runs WHERE study = ?1 AND run_id = ?2");
  for (const std::string& id : run_ids) {
    drop->bind_all(study, id);
    drop->run();
    drop->reset();
  }
  transaction.commit();
}

std::optional<Claim> ResultStore::claim_next(std::string_view study, std::string_view owner,
                                             std::chrono::seconds lease, Clock::time_point now,
                                             Shard shard) {
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw_store_error(db_.path(), fmt::format("invalid shard {}/{}: expected 0 <= index < count",
                                              shard.index, shard.count));
  }
  std::lock_guard lock(mutex_);
  const Clock::time_point expires = now + lease;
  Transaction transaction(db_);
  // One statement under the write lock: the choice and the claim cannot be split by another
  // process. `<=` lets a lease that ends exactly now be taken. study_runs_by_position lets the
  // search walk the study in order and stop at the first open run, instead of sorting it.
  ReusedStatement claim = db_.reuse(
      "UPDATE runs SET status = 'running', attempts = attempts + 1, lease_owner = ?1, "
      "lease_expires = ?2, started = ?3, error = NULL "
      "WHERE id = (SELECT r.id FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
      "            WHERE sr.study = ?4 AND sr.position % ?6 = ?7 AND (r.status = 'pending' OR "
      "                  (r.status = 'running' AND r.lease_expires <= ?5)) "
      "            ORDER BY sr.position, r.id LIMIT 1) "
      "RETURNING id, params_json, seed, attempts");
  claim->bind_all(owner, unix_seconds(expires), iso_utc(now), study, unix_seconds(now), shard.count,
                  shard.index);
  std::optional<Claim> result;
  if (claim->step()) {
    result = Claim{claim->column_text(0), claim->column_text(1), claim->column_int(2),
                   claim->column_int(3), expires};
    claim->run();
  }
  transaction.commit();
  return result;
}

bool ResultStore::renew_lease(std::string_view run_id, std::string_view owner,
                              std::chrono::seconds lease, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.reuse(
         "UPDATE runs SET lease_expires = ?1 "
         "WHERE id = ?2 AND status = 'running' AND lease_owner = ?3")
      ->bind_all(unix_seconds(now + lease), run_id, owner)
      .run();
  const bool renewed = db_.changes() == 1;
  transaction.commit();
  return renewed;
}

void ResultStore::release_run(std::string_view run_id, std::string_view owner) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  require_lease(db_, run_id, owner, "release");
  db_.reuse(
         "UPDATE runs SET status = 'pending', lease_owner = NULL, lease_expires = NULL "
         "WHERE id = ?1")
      ->bind_all(run_id)
      .run();
  transaction.commit();
}

void ResultStore::finish_run(const FinishedRun& run, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  require_lease(db_, run.run_id, run.owner, "finish");
  // Rows of an earlier attempt cannot exist (they are only written here), but a run reset by
  // hand in SQL might still have some; the new ones replace them.
  for (const char* sql :
       {"DELETE FROM drops WHERE run_id = ?1", "DELETE FROM results WHERE run_id = ?1",
        "DELETE FROM checkpoints WHERE run_id = ?1"}) {
    db_.reuse(sql)->bind_all(run.run_id).run();
  }
  // The column list is fixed by drop_columns, so the text is built once per process.
  static const std::string insert_drop_sql = fmt::format(
      "INSERT INTO drops (run_id, {}) VALUES (?1, {})", drop_column_list(), drop_placeholders(2));
  ReusedStatement insert_drop = db_.reuse(insert_drop_sql);
  for (const DropRecord& record : run.drops) {
    insert_drop->bind(1, std::string_view(run.run_id));
    bind_drop(*insert_drop, 2, record);
    insert_drop->run();
    insert_drop->reset();
  }
  ReusedStatement insert_result =
      db_.reuse("INSERT INTO results (run_id, name, value, unit) VALUES (?1, ?2, ?3, ?4)");
  for (const RunScalar& result : run.results) {
    insert_result->bind_all(run.run_id, result.name, result.value, result.unit);
    insert_result->run();
    insert_result->reset();
  }
  db_.reuse(
         "UPDATE runs SET status = 'done', error = NULL, finished = ?1, wall_s = ?2, host = ?3, "
         "code_version = ?4, lease_owner = NULL, lease_expires = NULL WHERE id = ?5")
      ->bind_all(iso_utc(now), run.wall_s, run.host, run.code_version, run.run_id)
      .run();
  transaction.commit();
}

void ResultStore::fail_run(std::string_view run_id, std::string_view owner, std::string_view reason,
                           Clock::time_point now) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  require_lease(db_, run_id, owner, "fail");
  db_.reuse(
         "UPDATE runs SET status = 'failed', error = ?1, finished = ?2, lease_owner = NULL, "
         "lease_expires = NULL WHERE id = ?3")
      ->bind_all(reason, iso_utc(now), run_id)
      .run();
  transaction.commit();
}

std::int64_t ResultStore::reset_failed(std::string_view study) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  // A retry starts from scratch: the failure may have come from the checkpointed state.
  db_.reuse(
         "DELETE FROM checkpoints WHERE run_id IN (SELECT r.id FROM runs r JOIN study_runs sr "
         "ON sr.run_id = r.id WHERE sr.study = ?1 AND r.status = 'failed')")
      ->bind_all(study)
      .run();
  db_.reuse(
         "UPDATE runs SET status = 'pending' WHERE status = 'failed' AND id IN "
         "(SELECT run_id FROM study_runs WHERE study = ?1)")
      ->bind_all(study)
      .run();
  const std::int64_t reset = db_.changes();
  transaction.commit();
  return reset;
}

}  // namespace sandpile::store
