// The disk contacts of add_disk_contacts (engine/effects/disk_contact.hpp) on a team of
// threads, in two passes: the pairs are evaluated side by side (each pair reads the state only)
// into per-pair forces, then every disk sums its own pairs' forces, one disk per thread, in
// the order of the pair list. That is the serial loop's order of additions for every disk, so
// the forces, torques, wake requests and overlap trips are the same bits as with one thread.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/effects/disk_contact.hpp"
#include "engine/parallel/pair_adjacency.hpp"
#include "engine/parallel/worker_team.hpp"

namespace sandpile {

// What the passes keep between steps: the pairs' layout by disk and per-pair results.
struct SplitContactScratch {
  PairAdjacency by_disk;
  std::vector<std::uint8_t> touching;
  std::vector<double> fx, fy;              // N, on the first disk
  std::vector<double> torque_i, torque_j;  // N m, r × tangential force, rotation only
  std::vector<OverlapGuard> guards;        // one per slice
  struct Watched {
    std::size_t pair;
    ContactGeometry geometry;
    PairForce force;
  };
  std::vector<std::vector<Watched>> watched;  // per slice, the contacts for the hook

  std::size_t memory_bytes() const {
    return by_disk.memory_bytes() + touching.capacity() +
           sizeof(double) *
               (fx.capacity() + fy.capacity() + torque_i.capacity() + torque_j.capacity());
  }
};

template <class Laws, class Hook>
void add_disk_contacts_split(Disks& d, typename Laws::SpinState& spins, const Material& mat,
                             const VerletList& neighbors, OverlapGuard& guard, Hook&& hook,
                             WorkerTeam& team, SplitContactScratch& s) {
  constexpr bool watching = watches_contacts<Hook>;
  const PairList& pairs = neighbors.pairs();
  const auto np = pairs.size();
  const auto slices = static_cast<std::size_t>(team.size());
  if (s.by_disk.built_for != neighbors.pairs_version() ||
      s.by_disk.start.size() != static_cast<std::size_t>(d.size()) + 1)
    s.by_disk.build(pairs, d.size(), neighbors.pairs_version());
  s.touching.resize(np);
  s.fx.resize(np);
  s.fy.resize(np);
  if constexpr (Laws::needs_rotation) {
    s.torque_i.resize(np);
    s.torque_j.resize(np);
  }
  s.guards.assign(slices, guard);
  if constexpr (watching) s.watched.resize(slices);

  team.run(np, [&](std::size_t first, std::size_t last, int slice) {
    auto& g = s.guards[static_cast<std::size_t>(slice)];
    DiskPairContact c;
    for (std::size_t p = first; p < last; ++p) {
      const bool touch = disk_pair_contact<Laws, watching>(d, spins, mat, pairs, p, g, c);
      s.touching[p] = touch;
      if (!touch) continue;
      s.fx[p] = c.fx;
      s.fy[p] = c.fy;
      if constexpr (Laws::needs_rotation) {
        s.torque_i[p] = d.radius[pairs.first[p]] * c.force.tangential;
        s.torque_j[p] = d.radius[pairs.second[p]] * c.force.tangential;
      }
      if constexpr (watching)
        s.watched[static_cast<std::size_t>(slice)].push_back({p, c.geometry, c.force});
    }
  });
  // The first trip in pair order, as the serial loop keeps it.
  for (const auto& g : s.guards)
    if (g.tripped && !guard.tripped) guard = g;
  if constexpr (watching)
    for (auto& list : s.watched) {
      for (const auto& w : list)
        hook(pairs.first[w.pair], pairs.second[w.pair], w.geometry, w.force);
      list.clear();
    }

  double* f = d.force.data();
  team.run(static_cast<std::size_t>(d.size()), [&](std::size_t first, std::size_t last, int) {
    for (std::size_t k = first; k < last; ++k) {
      const auto b = static_cast<std::size_t>(s.by_disk.start[k]);
      const auto e = static_cast<std::size_t>(s.by_disk.start[k + 1]);
      for (std::size_t a = b; a < e; ++a) {
        const auto code = s.by_disk.entry[a];
        const auto p = static_cast<std::size_t>(code >> 1);
        if (!s.touching[p]) continue;
        if (code & 1) {
          if constexpr (Laws::needs_rotation)
            spins.torque[static_cast<std::int64_t>(k)] -= s.torque_j[p];
          f[2 * k] -= s.fx[p];
          f[2 * k + 1] -= s.fy[p];
        } else {
          if constexpr (Laws::needs_rotation)
            spins.torque[static_cast<std::int64_t>(k)] -= s.torque_i[p];
          f[2 * k] += s.fx[p];
          f[2 * k + 1] += s.fy[p];
        }
      }
    }
  });
}

}  // namespace sandpile
