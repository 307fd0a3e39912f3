#include "engine/integrate/step_choice.hpp"

#include "engine/integrate/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {
// The derived step stays this far inside the stability bound.
constexpr double stable_fraction = 0.8;
}  // namespace

StepChoice choose_dt(const IntegratorChoice& integrator, const std::vector<PairKind>& kinds,
                     std::optional<double> user_dt_s, double steps_per_contact) {
  std::string limiting;
  const double bound = stability_bound(integrator, kinds, &limiting);
  if (user_dt_s) {
    if (!(*user_dt_s > 0)) throw std::invalid_argument("a positive time step in seconds");
    if (*user_dt_s > bound)
      throw std::invalid_argument(
          fmt::format("a step at most {:.4g} s, the stability bound of {} for the {} "
                      "(got {:.4g} s)",
                      bound, integrator.name(), limiting, *user_dt_s));
    return {*user_dt_s, false};
  }
  // The derived step never exceeds the stability bound: with the paper's γ_s, the viscous
  // friction of round grains, not their contact time, limits Gear-6 (see time_step.cpp).
  const auto ts = time_step_from_pairs(kinds, steps_per_contact);
  const double cap = stable_fraction * bound;
  return ts.dt_s > cap ? StepChoice{cap, true} : StepChoice{ts.dt_s, false};
}

}  // namespace sandpile
