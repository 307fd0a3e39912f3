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

// Contact of moving disk i with a fixed body (platform disk or wall) along unit normal n
// (pointing into disk i), given the overlap; r_j is the fixed body's radius (0 for a wall:
// it does not spin, so its surface speed is zero either way).
template <class Laws>
inline void add_fixed_contact(Disks& d, typename Laws::SpinState& spins, const Material& mat,
                              std::int32_t i, const Eigen::Vector2d& n, double overlap) {
  const Eigen::Vector2d v = d.velocity.col(i);
  ContactGeometry g{n, overlap, v.dot(n), d.mass[i], 0.0};
  if constexpr (Laws::needs_rotation)
    g.tangential_speed = v.dot(tangent_of(n)) - d.radius[i] * spins.omega[i];
  const PairForce f = Laws::evaluate(g, mat);
  Eigen::Vector2d force = f.normal * n;
  if constexpr (Laws::needs_rotation) {
    force += f.tangential * tangent_of(n);
    spins.torque[i] -= d.radius[i] * f.tangential;
  }
  d.force.col(i) += force;
}

}  // namespace sandpile
