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
  // 2: the step is bounded by the spin of a disk against six contacts (add_pair_kinds).
  static constexpr int revision = 2;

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
    // A disk spinning against n contacts, each with a fixed body (the platform, a sleeper) or a
    // neighbour spinning the same way, is braked at 2n·γ_s: the single pair's 3γ_s understates
    // it from two contacts on. At a step stable only for the pair, the friction of a loaded
    // disk in the packing overshoots every step, and the Coulomb cap holds it in a two-step
    // cycle that never decays (studies/paper/why/README.md, "Round grains that never rest").
    // Six contacts, the most equal disks can have; the stable fraction of the derived step
    // covers seven.
    kinds.push_back({"spin against six contacts", 0.0, 2 * 6 * c.material.tangential_damping,
                     m.lightest_disk, PairKind::Mode::spin, true});
  }
};

}  // namespace sandpile
