// Read-only status of a study's runs in a result store, and the cost estimate of study_check.hpp.
#include "sweep/study/study_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/protocol/runner.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"
#include "sweep/store/stored_study.hpp"
#include "sweep/study/scene_timing.hpp"
#include "sweep/study/study_identity.hpp"

namespace sandpile::sweep {

std::int64_t StoredStatus::count(const std::string& status) const {
  std::int64_t n = 0;
  for (const auto& [id, s] : status_by_id) n += s == status;
  return n;
}

StoredStatus read_stored_status(const std::filesystem::path& database, const Study& study) {
  StoredStatus out;
  // exists() first: even a read-only open must not be what creates the file.
  if (!std::filesystem::exists(database)) return out;
  out.database_exists = true;
  auto db = store::open_store_read_only(database);
  std::set<std::string> ids;
  for (const auto& r : study.runs) ids.insert(r.id);
  auto statement = db.prepare("SELECT id, status FROM runs");
  while (statement.step()) {
    auto id = statement.column_text(0);
    if (ids.count(id)) out.status_by_id.emplace(std::move(id), statement.column_text(1));
  }
  if (const auto stored = store::read_stored_study(db, study.name)) {
    out.change = study_change(study, *stored, database.string());
  }
  return out;
}

RunCost estimate_cost(const SceneConfig& scene) {
  RunCost cost;
  cost.dt_s = make_runner(scene)->dt();
  const double disks_per_grain = scene.model == GrainModel::composite ? 5 : 1;
  if (scene.drops()) {
    const auto& drop = scene.drop;
    const double g = scene.material.gravity;
    const double fall_s = g > 0 ? std::sqrt(2 * drop.height_m / g) : 0.0;
    const double n = static_cast<double>(drop.grains);
    const double grain_drops = n * (n + 1) / 2;  // Σ k for k = 1..N grains in motion
    const double per_event_min = (fall_s + drop.settle_window_s) / cost.dt_s;
    const double per_event_max = drop.max_time_s / cost.dt_s;
    cost.steps_min = n * per_event_min;
    cost.steps_max = n * per_event_max;
    cost.disk_steps_min = per_event_min * disks_per_grain * grain_drops;
    cost.disk_steps_max = per_event_max * disks_per_grain * grain_drops;
    return cost;
  }
  double disks = 0;
  for (const auto& b : scene.bodies) disks += b.kind == BodySpec::Kind::grain ? 5 : 1;
  cost.steps_min = cost.steps_max = std::ceil(*scene.run_until_s / cost.dt_s);
  cost.disk_steps_min = cost.disk_steps_max = cost.steps_min * disks;
  return cost;
}

namespace {

// "study.toml, run 1a2b3c4d5e6f (L/r = 4, seed 1)": where a study's scene is wrong.
std::string run_source(const Study& study, const RunPlan& run) {
  return fmt::format("{}, run {} ({})", study.path, run.id.substr(0, 12), run.label);
}

}  // namespace

StudyEstimate validate_study(const Study& study) {
  StudyEstimate estimate;
  constexpr int shown_warnings = 3;  // a study of a thousand runs needs no thousand lines
  int tiny_steps = 0;
  for (const RunPlan& run : study.runs) {
    estimate.costs.push_back(estimate_cost(run.scene));
    const double dt = estimate.costs.back().dt_s;
    check_scene_timing(run.scene, dt, run_source(study, run));
    if (dt < smallest_sensible_dt_s && ++tiny_steps > shown_warnings) continue;
    if (dt < smallest_sensible_dt_s) {
      estimate.warnings.push_back(fmt::format(
          "{}: run {} ({}): time step {:.3g} s is below {:.0e} s, so one drop takes at least "
          "{:.3g} steps; scene.dt, or without it the stiffest pair of [material] (Y, gamma, "
          "alpha, gamma_sp, density) and steps_per_contact, set it",
          study.path, run.id.substr(0, 12), run.label, dt, smallest_sensible_dt_s,
          run.scene.drops()
              ? estimate.costs.back().steps_min /
                    static_cast<double>(std::max<std::int64_t>(1, run.scene.drop.grains))
              : estimate.costs.back().steps_min));
    }
  }
  if (tiny_steps > shown_warnings) {
    estimate.warnings.push_back(fmt::format("{}: {} more runs with a time step below {:.0e} s",
                                            study.path, tiny_steps - shown_warnings,
                                            smallest_sensible_dt_s));
  }
  return estimate;
}

}  // namespace sandpile::sweep
