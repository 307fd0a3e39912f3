// The choice of the time step (SPEC 3) from the kinds of pair a scene can produce: a user's
// step, checked against the integrator's stability bound, or t_c / steps_per_contact capped
// below that bound.
#pragma once

#include <optional>
#include <vector>

#include "engine/integrate/integrator.hpp"
#include "engine/integrate/time_step.hpp"

namespace sandpile {

// Throws std::invalid_argument, saying what step was expected, for a user step that is not
// positive or is above the bound. `kinds` must not be empty.
double choose_dt(const IntegratorChoice& integrator, const std::vector<PairKind>& kinds,
                 std::optional<double> user_dt_s, double steps_per_contact);

}  // namespace sandpile
