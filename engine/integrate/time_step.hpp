// The time step from the stiffest, lightest pair (SPEC 3): t_c = π/ω_d per kind of pair,
// dt = min t_c / n; and the stability bound of each integrator on the damped oscillator
// x'' = −ω0² x − γ x', computed from its amplification matrix, against which a user's dt is
// checked.
#pragma once

#include <string>
#include <vector>

#include "engine/integrate/integrator.hpp"

namespace sandpile {

// One kind of interaction: force −k x − γ m_eff ẋ on the relative coordinate, so the pair
// obeys ẍ = −(k/m_eff) x − γ ẋ.
struct PairKind {
  // normal: a damped oscillator on the contact or spring axis; tangential: the sliding and
  // rolling of two disks under viscous friction (translation and spin integrated together);
  // spin: one disk's spin braked by the viscous friction of all its contacts at once (the
  // rotation integrator alone).
  enum class Mode { normal, tangential, spin };
  std::string name;           // e.g. "corner–corner contact"
  double stiffness = 0;       // k, kg/s²
  double damping_rate = 0;    // γ, 1/s (already including any geometric factor)
  double effective_mass = 1;  // m_eff, kg
  Mode mode = Mode::normal;
  // A mode of several bonds on one disk rather than a pair: it bounds the step's stability
  // but has no contact time of its own.
  bool stability_only = false;

  double omega0() const;        // sqrt(k/m_eff), rad/s
  double contact_time() const;  // π/ω_d; overdamped: π over the fastest relaxation rate
};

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
