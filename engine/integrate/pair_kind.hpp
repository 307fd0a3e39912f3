// What an effect says about the pairs it makes (add_pair_kinds, engine/effects/effect.hpp) and
// the time step is chosen from (time_step.hpp): a damped oscillator per kind of pair.
#pragma once

#include <string>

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

}  // namespace sandpile
