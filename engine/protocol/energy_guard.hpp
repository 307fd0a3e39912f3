// The energy guard of the step: kinetic energy can never exceed what the scene started with
// plus all the potential energy it could release; far above that, the integration has blown
// up, and the run ends with a typed reason (InstabilityError) instead of numbers.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "engine/protocol/instability.hpp"
#include "engine/scene/scene_config.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

// J, translational plus rotational when the scene spins (SpinState is Spins or NoSpins).
template <class SpinState>
double kinetic_energy(const World& w, const SpinState& spins) {
  const auto& d = w.disks;
  double e =
      0.5 * (d.mass.matrix().transpose() * d.velocity.colwise().squaredNorm().transpose()).value();
  if constexpr (requires { spins.inv_inertia; })
    e += 0.5 * (spins.omega.square() / spins.inv_inertia).sum();
  return e;
}

// The height below which no disk can fall within a drop: the reference of the field energy
// that the budget may release, m.
inline double budget_floor_y(const World& w) {
  const auto& d = w.disks;
  return d.size() > 0 ? d.position.row(1).minCoeff() - 10 * d.radius.maxCoeff() : 0.0;
}

inline void check_energy(double kinetic_j, double budget_j, const GuardParams& guard,
                         std::int64_t step, double time_s) {
  if (!std::isfinite(kinetic_j)) fail_non_finite(step, time_s);
  const double limit = guard.energy_growth_factor * budget_j;
  if (budget_j > 0 && kinetic_j > limit)
    throw InstabilityError(
        InstabilityKind::energy_blow_up, step, time_s,
        fmt::format("kinetic energy {:.3g} J exceeds {:.3g} × the energy budget {:.3g} J",
                    kinetic_j, guard.energy_growth_factor, budget_j));
}

}  // namespace sandpile
