// The disks' state at an instant between two steps. Runs with different steps never land on
// the same instants, so comparing their trajectories needs each run's state at common sample
// times; a cubic Hermite interpolant through the positions and velocities at both ends of the
// step is exact for cubic motion and errs by O(dt⁴) otherwise, far below what is compared.
#pragma once

#include <Eigen/Core>

namespace sandpile {

struct DiskStates {
  Eigen::Matrix2Xd position;  // m
  Eigen::Matrix2Xd velocity;  // m/s
};

// The state at time t ∈ [t0, t1] from the states at t0 and t1 (same disks, t1 > t0).
// Throws std::invalid_argument when the two states hold different numbers of disks.
DiskStates interpolate_states(const DiskStates& at_t0, double t0, const DiskStates& at_t1,
                              double t1, double t);

}  // namespace sandpile
