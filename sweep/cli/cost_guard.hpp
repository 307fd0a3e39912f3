// The one cost guard of `check` and `run`: which runs `run` would start, what they cost on one
// core, and whether `run` asks for --force. Both commands call this, so `check` cannot say
// "13 days, run asks for --force" while `run` estimates 6 days and starts.
#pragma once

#include <cstdint>
#include <filesystem>

#include "sweep/cli/cost_rate.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/study/study.hpp"
#include "sweep/study/study_check.hpp"

namespace sandpile::cli {

struct CostVerdict {
  std::int64_t runs = 0;  // that `run` would start
  double disk_steps_min = 0, disk_steps_max = 0;
  CostRate rate;
  WallTime wall;
  bool needs_force() const { return wall.min_s > force_threshold_core_s; }
};

// The runs of the study in the shard that are not done (failed ones only with retry_failed),
// weighed at cost_rate(database). `database` may be empty or missing.
CostVerdict weigh_runs(const sweep::Study& study, const sweep::StudyEstimate& estimate,
                       const sweep::StoredStatus& stored, const std::filesystem::path& database,
                       bool retry_failed = false, const store::Shard& shard = {});

}  // namespace sandpile::cli
