// The geometry of one contact, computed once per pair and handed to every pair law
// (STYLE: one pass per pair). n points from j to i; for a platform disk or a wall, j is fixed.
#pragma once

#include <Eigen/Core>

namespace sandpile {

struct ContactGeometry {
  Eigen::Vector2d normal;   // unit, from j towards i
  double overlap_m;         // ξ = r_i + r_j − d (> 0 in contact)
  double normal_speed;      // (v_i − v_j)·n, m/s; negative while approaching
  double effective_mass;    // m_eff, kg (Eq. 4); m_i against a fixed body
  double tangential_speed;  // v_t = (v_i − v_j)·t − (r_i ω_i + r_j ω_j), m/s (SPEC 2.3)
};

// The force of a pair on disk i: F_N n + F_S t; disk j gets the opposite.
struct PairForce {
  double normal = 0;      // F_N, N
  double tangential = 0;  // F_S, N, along t = ẑ × n
};

// ½ Y ξ², J: the elastic energy of one contact of overlap ξ (none apart), whatever it touches.
inline double contact_energy(double normal_stiffness, double overlap_m) {
  return overlap_m > 0 ? 0.5 * normal_stiffness * overlap_m * overlap_m : 0.0;
}

}  // namespace sandpile
