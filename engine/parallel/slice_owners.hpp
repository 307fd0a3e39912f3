// Which disks a slice of the pair loop may sum itself. A disk whose pairs all fall in one slice
// of the loop (slice s of n pairs being [n·s/K, n·(s+1)/K), WorkerTeam's cut) gets every force
// it is owed from that slice's thread, in pair order: the serial loop's additions in the
// serial order, so the thread adds them in place. The others, near a cut, are owed by two
// slices and are summed afterwards from per-pair results (split_disk_contacts.hpp). The pair
// list runs cell row by cell row, so with a few threads nearly every disk has one owner.
//
// Two owners' disks whose forces (or torques) share a cache line would bounce the line between
// cores at every pair: those disks are summed afterwards too. A pile's disks are numbered in
// the order they were dropped, not in space, and there that is most of the cost it saves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandpile {

struct PairAdjacency;

struct SliceOwners {
  static constexpr std::int16_t deferred = -1;
  // Per disk: the slice that sums its forces, or `deferred`. Disks without pairs are deferred
  // too (nothing is owed to them).
  std::vector<std::int16_t> owner;
  std::vector<std::int32_t> deferred_disks;  // ascending, those with pairs only
  // What the layout was made for: rebuilt when any of them changes.
  std::uint64_t pairs_version = ~std::uint64_t{0};
  int slices = 0;
  const void* force = nullptr;
  const void* torque = nullptr;

  bool built_for(std::uint64_t version, int k, const void* f, const void* t) const {
    return pairs_version == version && slices == k && force == f && torque == t;
  }
  // From the layout of `pairs` pairs by disk, for `k` slices, with the force array f (two
  // doubles per disk) and the torque array t (one per disk; null without rotation).
  void build(const PairAdjacency& by_disk, std::size_t pairs, int k, const double* f,
             const double* t, std::uint64_t version);
  std::size_t memory_bytes() const {
    return sizeof(std::int16_t) * owner.capacity() +
           sizeof(std::int32_t) * deferred_disks.capacity();
  }
};

}  // namespace sandpile
