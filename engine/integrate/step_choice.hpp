// The choice of the time step (SPEC 3) from the kinds of pair a scene can produce: a user's
// step, checked against the integrator's stability bound, or t_c / steps_per_contact capped
// below that bound.
#pragma once

#include <optional>
#include <vector>

#include "engine/integrate/integrator.hpp"
#include "engine/integrate/pair_kind.hpp"

namespace sandpile {

struct StepChoice {
  double dt_s = 0;
  // The step derived from the contact time was above the stability bound and was cut to a
  // fraction of it (a user's step is never capped: above the bound it is refused).
  bool capped = false;
};

// Throws std::invalid_argument, saying what step was expected, for a user step that is not
// positive or is above the bound. `kinds` must not be empty.
StepChoice choose_dt(const IntegratorChoice& integrator, const std::vector<PairKind>& kinds,
                     std::optional<double> user_dt_s, double steps_per_contact);

}  // namespace sandpile
