// The inner level of force composition: the pair laws of a scene (normal contact, friction)
// inlined into one evaluation per contact, whatever the source of the pair (disk, platform
// disk, wall). A law absent from the list costs nothing.
#pragma once

#include <cmath>

#include "engine/effects/contact_geometry.hpp"
#include "engine/effects/effect.hpp"
#include "engine/state/disks.hpp"
#include "engine/state/material.hpp"

namespace sandpile {

// Stands in for the spin arrays in scenes without rotation; never read.
struct NoSpins {};

// The spins of a scene, or null for a scene without rotation.
inline Spins* spins_or_null(Spins& s) {
  return &s;
}
inline const Spins* spins_or_null(const Spins& s) {
  return &s;
}
inline Spins* spins_or_null(NoSpins&) {
  return nullptr;
}
inline const Spins* spins_or_null(const NoSpins&) {
  return nullptr;
}

template <class... Laws>
struct PairLaws {
  static constexpr bool needs_rotation = (effect_needs_rotation<Laws>() || ...);
  using SpinState = std::conditional_t<needs_rotation, Spins, NoSpins>;

  static PairForce evaluate(const ContactGeometry& g, const Material& m) {
    PairForce f;
    (Laws::pair_force(g, m, f), ...);
    return f;
  }
};

// Overlap guard: the first contact whose overlap exceeds a fraction of the smaller radius.
struct OverlapGuard {
  double max_fraction = 0.5;
  bool tripped = false;
  std::int32_t first = -1, second = -1;  // second is −1 for a platform disk or a wall
  double fraction = 0;

  void check(double overlap, double r_i, double r_j, std::int32_t i, std::int32_t j) {
    const double r_min = r_i < r_j ? r_i : r_j;
    if (overlap > max_fraction * r_min && !tripped) {
      tripped = true;
      first = i;
      second = j;
      fraction = overlap / r_min;
    }
  }
};

// Contact of moving disk i with a fixed body (platform disk or wall) along the unit normal
// (nx, ny) (pointing into disk i), given the overlap; r_j is the fixed body's radius (0 for a
// wall: it does not spin, so its surface speed is zero either way). Component by component, as
// disk_pair_contact and for the same reason: a normal built as a Vector2d from two quotients
// is stored as two scalars and read back as one packed load the CPU cannot forward.
template <class Laws>
inline void add_fixed_contact(Disks& d, typename Laws::SpinState& spins, const Material& mat,
                              std::int32_t i, double nx, double ny, double overlap) {
  const double vx = d.velocity(0, i), vy = d.velocity(1, i);
  ContactGeometry g;
  g.normal.x() = nx;
  g.normal.y() = ny;
  g.overlap_m = overlap;
  g.normal_speed = vx * nx + vy * ny;
  g.effective_mass = d.mass[i];
  g.tangential_speed = 0.0;
  if constexpr (Laws::needs_rotation)
    g.tangential_speed = (vx * -ny + vy * nx) - d.radius[i] * spins.omega[i];
  const PairForce f = Laws::evaluate(g, mat);
  double fx = f.normal * nx, fy = f.normal * ny;
  if constexpr (Laws::needs_rotation) {
    fx += f.tangential * -ny;
    fy += f.tangential * nx;
    spins.torque[i] -= d.radius[i] * f.tangential;
  }
  d.force(0, i) += fx;
  d.force(1, i) += fy;
}

}  // namespace sandpile
