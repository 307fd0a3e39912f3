// The time step from the stiffest, lightest pair (SPEC 3): t_c = π/ω_d per kind of pair,
// dt = min t_c / n; and the stability bound of each integrator on the damped oscillator
// x'' = −ω0² x − γ x', computed from its amplification matrix, against which a user's dt is
// checked.
#pragma once

#include <string>
#include <vector>

#include "engine/integrate/integrator.hpp"
#include "engine/integrate/pair_kind.hpp"

namespace sandpile {

struct TimeStep {
  double dt_s = 0;
  double contact_time_s = 0;  // the shortest t_c
  std::string limiting_pair;  // which kind set it
};

// dt = (shortest contact time of the normal kinds) / steps_per_contact.
TimeStep time_step_from_pairs(const std::vector<PairKind>& kinds, double steps_per_contact);

// Largest dt for which the integrator's amplification matrix on this kind has spectral
// radius ≤ 1 (to 1e-9): beyond it, errors grow geometrically.
double stability_bound(const IntegratorChoice& choice, const PairKind& kind);

// The tightest bound over all kinds; `which` gets the name of the limiting kind.
double stability_bound(const IntegratorChoice& choice, const std::vector<PairKind>& kinds,
                       std::string* which);

// Spectral radius of one step of the integrator on the kind at step dt (exposed for tests).
double amplification_radius(const IntegratorChoice& choice, const PairKind& kind, double dt_s);

}  // namespace sandpile
