// Tangential force of round grains (Eq. 7–10) in the Haff–Werner form (SPEC 2.3, 8.2):
// viscous below the Coulomb limit, capped at μ|F_N|. A pair law only: it acts inside every
// contact, after NormalContact (it reads the normal force), and its torques are applied where
// the contact is. Needs the spin of every disk.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "engine/effects/contact_geometry.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/integrate/pair_kind.hpp"
#include "engine/state/material.hpp"

namespace sandpile {

struct CoulombFriction {
  static constexpr std::string_view name = "friction";
  static constexpr bool needs_rotation = true;

  // F_S = −sign(v_t)·min(γ_s m_eff |v_t|, μ |F_N|), with F_N including its damping part
  // (as LAMMPS gran/hooke).
  static void pair_force(const ContactGeometry& g, const Material& m, PairForce& f) {
    const double viscous = m.tangential_damping * g.effective_mass * std::abs(g.tangential_speed);
    const double limit = m.friction_coefficient * std::abs(f.normal);
    f.tangential = -std::copysign(std::min(viscous, limit), g.tangential_speed);
  }

  template <class Config>
  static void add_pair_kinds(const Config& c, const SceneMasses& m, std::vector<PairKind>& kinds) {
    // Sliding of two disks with I = m r²/2: the tangential speed relaxes at 3γ_s.
    kinds.push_back({"tangential damping", 0.0, c.material.tangential_damping, m.lightest_disk / 2,
                     PairKind::Mode::tangential});
  }
};

}  // namespace sandpile
