#include "sweep/cli/stored_heap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "sweep/cli/resolve_run.hpp"
#include "sweep/scheduler/run_checkpoint.hpp"
#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/statement.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::cli {

StoredHeap load_stored_heap(const std::string& db_path, const std::string& run_prefix) {
  store::SqliteDb db(db_path, store::OpenMode::read_only);
  StoredHeap heap;
  heap.run_id = resolve_run(db, run_prefix);
  const std::string& id = heap.run_id;

  store::Statement run = db.prepare(
      "SELECT r.status, r.params_json, r.study, s.study_text FROM runs r "
      "LEFT JOIN studies s ON s.name = r.study WHERE r.id = ?1");
  run.bind_all(std::string_view(id));
  run.step();
  const std::string status = run.column_text(0);
  const std::string params = run.column_text(1);
  const std::string study_name = run.column_text(2);
  if (run.column_is_null(3)) {
    throw std::runtime_error(fmt::format(
        "{}: run {} belongs to study '{}', whose text is not stored", db.path(), id, study_name));
  }
  const sweep::Study study = sweep::load_study_text(
      run.column_text(3), fmt::format("{} (study '{}')", db.path(), study_name));
  const auto plan = std::ranges::find(study.runs, params, &sweep::RunPlan::params_json);
  if (plan == study.runs.end()) {
    throw std::runtime_error(fmt::format(
        "{}: the parameters of run {} are not among the runs of its study '{}' as this build "
        "expands it: {}",
        db.path(), id, study_name, params));
  }
  heap.scene = plan->scene;
  if (plan->id != id) {
    heap.warning = fmt::format(
        "run {} was stored by another model version (this build gives its parameters the id "
        "{}); its scene is read as this build reads its study, so a default that changed "
        "between the versions applies",
        id.substr(0, 12), plan->id.substr(0, 12));
  }

  store::Statement checkpoint = db.prepare("SELECT state FROM checkpoints WHERE run_id = ?1");
  checkpoint.bind_all(std::string_view(id));
  if (!checkpoint.step()) {
    throw std::runtime_error(fmt::format(
        "{}: run {} ({}) has no checkpoint: only a run that was stopped before its end keeps "
        "its heap",
        db.path(), id, status));
  }
  scheduler::RunCheckpoint state;
  try {
    state = scheduler::decode_checkpoint(checkpoint.column_blob(0));
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("{}: the checkpoint of run {} cannot be read: {}", db.path(), id, e.what()));
  }
  heap.engine = std::move(state.engine);
  heap.drops = static_cast<std::int64_t>(state.drops.size());
  heap.wall_s = state.wall_s;
  return heap;
}

}  // namespace sandpile::cli
