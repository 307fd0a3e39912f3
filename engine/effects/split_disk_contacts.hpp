// The disk contacts of add_disk_contacts (engine/effects/disk_contact.hpp) on a team of
// threads, in two passes: the pairs are evaluated side by side (each pair reads the state only)
// into per-pair forces, then every disk sums its own pairs' forces, one disk per thread, in
// the order of the pair list. That is the serial loop's order of additions for every disk, so
// the forces, torques, wake requests and overlap trips are the same bits as with one thread.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/effects/disk_contact.hpp"
#include "engine/neighbors/pair_adjacency.hpp"
#include "engine/parallel/worker_team.hpp"

namespace sandpile {

// What the passes keep between steps: the pairs' layout by disk and per-pair results.
struct SplitContactScratch {
  PairAdjacency by_disk;
  // Pair p's result at [stride·p, stride·(p + 1)): what the serial loop adds to its first disk's
  // force, to its second disk's (N), and with rotation to their torques (N m); −0.0 throughout
  // for a pair that does not touch. One record per pair, read by the second pass in one place.
  std::vector<double> results;
  std::vector<OverlapGuard> guards;  // one per slice
  struct Watched {
    std::size_t pair;
    ContactGeometry geometry;
    PairForce force;
  };
  std::vector<std::vector<Watched>> watched;  // per slice, the contacts for the hook

  std::size_t memory_bytes() const {
    return by_disk.memory_bytes() + sizeof(double) * results.capacity();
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
  constexpr std::size_t stride = Laws::needs_rotation ? 6 : 4;
  s.results.resize(stride * np);
  s.guards.assign(slices, guard);
  if constexpr (watching) s.watched.resize(slices);

  double* r = s.results.data();
  team.run(np, [&](std::size_t first, std::size_t last, int slice) {
    auto& g = s.guards[static_cast<std::size_t>(slice)];
    DiskPairContact c;
    for (std::size_t p = first; p < last; ++p) {
      double* out = r + stride * p;
      if (!disk_pair_contact<Laws, watching>(d, spins, mat, pairs, p, g, c)) {
        for (std::size_t q = 0; q < stride; ++q) out[q] = -0.0;
        continue;
      }
      // The serial loop's f_j −= fx is f_j + (−fx), bit for bit (IEEE 754 defines it so).
      out[0] = c.fx;
      out[1] = c.fy;
      out[2] = -c.fx;
      out[3] = -c.fy;
      if constexpr (Laws::needs_rotation) {
        out[4] = -(d.radius[pairs.first[p]] * c.force.tangential);
        out[5] = -(d.radius[pairs.second[p]] * c.force.tangential);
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

  // A pair that does not touch adds −0.0 where the serial loop adds nothing: the same bits,
  // since x + (−0.0) is x for every x, ±0.0 included. Adding without a test spares the second
  // pass a branch that mispredicted on half the pairs of a bed.
  double* f = d.force.data();
  team.run(static_cast<std::size_t>(d.size()), [&](std::size_t first, std::size_t last, int) {
    for (std::size_t k = first; k < last; ++k) {
      const auto b = static_cast<std::size_t>(s.by_disk.start[k]);
      const auto e = static_cast<std::size_t>(s.by_disk.start[k + 1]);
      for (std::size_t a = b; a < e; ++a) {
        const auto code = static_cast<std::size_t>(s.by_disk.entry[a]);
        const std::size_t side = code & 1;
        const double* in = r + stride * (code >> 1);
        f[2 * k] += in[2 * side];
        f[2 * k + 1] += in[2 * side + 1];
        if constexpr (Laws::needs_rotation)
          spins.torque[static_cast<std::int64_t>(k)] += in[4 + side];
      }
    }
  });
}

}  // namespace sandpile
