// Elastic energy of a scene: overlaps of disk pairs, platform and wall contacts, and stretched
// springs, for the effects the scene has. Used by the energy guard and by tests of
// conservation; not on the hot path.
#pragma once

#include <cmath>

#include "engine/neighbors/overlapping_pairs.hpp"
#include "engine/neighbors/verlet_list.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile {

template <class S>
double scene_elastic_energy(const World& w, const VerletList& neighbors, const SceneConfig& c) {
  const auto& d = w.disks;
  const double half_y = 0.5 * c.material.normal_stiffness;
  auto overlap_energy = [&](double xi) { return xi > 0 ? half_y * xi * xi : 0.0; };
  double e = 0;
  // Platform pairs are listed only in scenes with the platform.
  for_each_overlap(
      w, neighbors,
      [&](std::int32_t, std::int32_t, const Eigen::Vector2d&, double, double xi) {
        e += overlap_energy(xi);
      },
      [&](std::int32_t, const Eigen::Vector2d&, double, double xi) { e += overlap_energy(xi); });
  if constexpr (S::template has<Walls>) {
    for (std::int32_t i = 0; i < d.size(); ++i) {
      const double r = d.radius[i], x = d.position(0, i), y = d.position(1, i);
      e +=
          overlap_energy(r - y) + overlap_energy(r - x) + overlap_energy(x - (c.walls.width_m - r));
    }
  }
  if constexpr (S::template has<GrainSprings>) {
    const auto& s = w.springs;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double ext =
          s.rest_length[k] - (d.position.col(s.first[k]) - d.position.col(s.second[k])).norm();
      e += 0.5 * c.material.spring_stiffness * ext * ext;
    }
  }
  return e;
}

}  // namespace sandpile
