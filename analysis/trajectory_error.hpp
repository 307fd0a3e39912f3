// How far a run's trajectory is from a reference run of the same scene: the accuracy study's
// measure (c). Both runs are sampled at the same instants (sweep/scheduler/probe_executor.hpp),
// so the deviation is a plain distance between positions, with no time shift to correct.
#pragma once

#include <span>
#include <vector>

#include "analysis/result.hpp"

namespace sandpile::analysis {

struct PositionSample {
  double time_s = 0;
  std::vector<double> x_m, y_m;  // one per disk, in the same disk order in every run
};

// sqrt(mean over samples and disks of |x − x_ref|²), m. An error names the first sample whose
// instant or disk count differs: such runs are not of one scene and cannot be compared.
Result<double> trajectory_rms_deviation(std::span<const PositionSample> run,
                                        std::span<const PositionSample> reference);

}  // namespace sandpile::analysis
