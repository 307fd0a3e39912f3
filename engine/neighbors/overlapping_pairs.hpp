// The listed pairs that overlap, with their geometry, for the code that reads contacts outside
// the force loop (elastic energy, the support check of sleeping). The force loops compute the
// same geometry fused with the pair laws and do not use this.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

#include "engine/neighbors/verlet_list.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

// disk_pair(i, j, offset, dist, overlap) with offset = x_i − x_j, for the listed disk pairs with
// overlap > 0.
template <class DiskPair>
void for_each_disk_overlap(const World& w, const VerletList& list, DiskPair&& disk_pair) {
  const auto& d = w.disks;
  const auto& pairs = list.pairs();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto i = pairs.first[p], j = pairs.second[p];
    const Eigen::Vector2d offset = d.position.col(i) - d.position.col(j);
    const double dist = offset.norm(), overlap = d.radius[i] + d.radius[j] - dist;
    if (overlap > 0) disk_pair(i, j, offset, dist, overlap);
  }
}

// platform_pair(k, offset, dist, overlap) with offset from the platform disk to disk k.
template <class PlatformPair>
void for_each_platform_overlap(const World& w, const VerletList& list,
                               PlatformPair&& platform_pair) {
  if (!w.platform) return;
  const auto& d = w.disks;
  const auto& pp = list.platform_pairs();
  const auto& px = w.platform->x();
  const auto& pr = w.platform->radius();
  for (std::size_t p = 0; p < pp.size(); ++p) {
    const auto k = pp.disk[p];
    const auto q = static_cast<std::size_t>(pp.platform[p]);
    const Eigen::Vector2d offset{d.position(0, k) - px[q], d.position(1, k)};
    const double dist = std::hypot(offset.x(), offset.y()), overlap = d.radius[k] + pr[q] - dist;
    if (overlap > 0) platform_pair(k, offset, dist, overlap);
  }
}

template <class DiskPair, class PlatformPair>
void for_each_overlap(const World& w, const VerletList& list, DiskPair&& disk_pair,
                      PlatformPair&& platform_pair) {
  for_each_disk_overlap(w, list, disk_pair);
  for_each_platform_overlap(w, list, platform_pair);
}

}  // namespace sandpile
