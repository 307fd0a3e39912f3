// The normal coefficient of restitution of a two-disk collision, measured from the velocities
// before and after and predicted by the linear spring–dashpot: the accuracy study's check of
// how well an integrator resolves one contact (SPEC 2.2, 8.1).
#pragma once

#include <Eigen/Core>

#include "engine/state/material.hpp"

namespace sandpile {

// e = exp(−γ t_c/2), t_c = π/ω_d, ω_d = sqrt(Y/m_eff − (γ/2)²); 0 when the contact is
// overdamped (the disks never separate by themselves).
double analytic_restitution(const Material& material, double effective_mass_kg);

struct TwoDiskMotion {
  Eigen::Vector2d x1, x2;  // m, centres before the collision (they fix the normal)
  Eigen::Vector2d v1_before, v2_before, v1_after, v2_after;  // m/s
};

// −(v2 − v1)·n after over (v2 − v1)·n before, n the unit vector from disk 1 to disk 2 before the
// collision. NaN when the disks do not approach along n before (no collision to measure).
double measured_restitution(const TwoDiskMotion& motion);

}  // namespace sandpile
