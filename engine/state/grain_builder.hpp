// Builders of the two grain models: the five-disk composite grain (Eq. 5, 6; its geometry,
// Eq. 1, in grain_geometry.hpp) and the round disk (SPEC 2.3), appended to a World with their
// masses ρ·π·r².
#pragma once

#include <Eigen/Core>

#include "engine/state/grain_geometry.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct CompositeGrainSpec {
  Eigen::Vector2d centre{0, 0};      // m
  double side_m = 3e-3;              // L
  double corner_radius_m = 0.75e-3;  // r = L / (L/r)
  double angle_rad = 0;              // orientation of the square
  Eigen::Vector2d velocity{0, 0};    // m/s, of every disk (rigid translation)
  double omega_rad_s = 0;            // rigid rotation rate of the whole grain
};

// Appends the grain, its five disks (centre disk last) and eight springs: four edges
// (rest L) and four spokes (rest L/√2); diagonal corners have none (Eq. 6).
std::int32_t add_composite_grain(World& world, const CompositeGrainSpec& spec, double density);

// Appends a round grain of one disk; returns the grain index.
std::int32_t add_round_grain(World& world, const Eigen::Vector2d& centre, double radius_m,
                             double density, const Eigen::Vector2d& velocity = {0, 0});

inline double disk_mass(double radius_m, double density) {
  return density * 3.14159265358979323846 * radius_m * radius_m;
}

}  // namespace sandpile
