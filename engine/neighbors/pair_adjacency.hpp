// For each disk, the pairs of a list it belongs to, in list order: what lets a team of threads
// sum the forces of a pair loop per disk, each disk by one thread, adding its pairs' forces in
// the order the serial loop (one pass over the pairs, adding to both disks) adds them. The same
// additions in the same order give the same bits.
#pragma once

#include <cstdint>
#include <vector>

namespace sandpile {

struct PairList;

struct PairAdjacency {
  // Entries of disk k: entry[start[k]] … entry[start[k + 1] − 1], each (p << 1) | side, side 1
  // when k is the pair's second disk (the one the serial loop subtracts from).
  std::vector<std::int32_t> start, entry;
  std::uint64_t built_for = ~std::uint64_t{0};  // VerletList::pairs_version() of the build

  // Lays out the pairs of `pairs` for `disks` disks (a counting sort, O(pairs + disks)).
  void build(const PairList& pairs, std::int32_t disks, std::uint64_t version);
  std::size_t memory_bytes() const {
    return sizeof(std::int32_t) * (start.capacity() + entry.capacity());
  }
};

}  // namespace sandpile
