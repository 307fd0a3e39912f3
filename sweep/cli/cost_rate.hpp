// How fast this machine integrates, to turn the disk-steps of study_check.hpp into wall time
// for `check` and `run`: the rate of the runs already done in the store when it has enough of
// them, else a short calibration of this build on a composite heap (about half a second),
// cached per build.
#pragma once

#include <filesystem>
#include <string>

#include "sweep/study/study_check.hpp"

namespace sandpile::cli {

struct CostRate {
  double disk_steps_per_s = 0;
  std::string source;  // "measured on this build", "3 done runs in results.sqlite", ...
};

// `database` may be empty or missing. SANDPILE_DISK_STEPS_PER_S, when set, is taken as the
// rate (a cluster whose login node is not its compute node); it must be a finite number > 0,
// the whole of its text, or std::runtime_error names it. Otherwise the lower of the store's
// rate and this build's calibration.
CostRate cost_rate(const std::filesystem::path& database);

// `run` asks for --force when the runs it would start need at least this much of one core.
inline constexpr double force_threshold_core_s = 7 * 24 * 3600.0;  // a week

struct WallTime {
  double min_s = 0, max_s = 0;  // on one core
};
WallTime wall_time(double disk_steps_min, double disk_steps_max, const CostRate& rate);

}  // namespace sandpile::cli
