#include "engine/parallel/slice_owners.hpp"

#include <algorithm>
#include <cstdint>

#include "engine/parallel/pair_adjacency.hpp"

namespace sandpile {

namespace {

constexpr std::uintptr_t cache_line = 64;

std::uintptr_t line_of(const double* p) {
  return reinterpret_cast<std::uintptr_t>(p) / cache_line;
}

// Defers every owned disk of a run of disks whose `stride` doubles from `base` lie in one
// cache line, when the run holds disks of two owners.
void defer_shared_lines(std::vector<std::int16_t>& owner, const double* base, std::size_t stride) {
  const std::size_t n = owner.size();
  for (std::size_t b = 0; b < n;) {
    const std::uintptr_t line = line_of(base + stride * b);
    std::size_t e = b + 1;
    while (e < n && line_of(base + stride * e) == line) ++e;
    std::int16_t first = SliceOwners::deferred;
    bool mixed = false;
    for (std::size_t k = b; k < e; ++k) {
      if (owner[k] == SliceOwners::deferred) continue;
      if (first == SliceOwners::deferred) first = owner[k];
      mixed = mixed || owner[k] != first;
    }
    if (mixed)
      for (std::size_t k = b; k < e; ++k) owner[k] = SliceOwners::deferred;
    b = e;
  }
}

}  // namespace

void SliceOwners::build(const PairAdjacency& by_disk, std::size_t pairs, int k, const double* f,
                        const double* t, std::uint64_t version) {
  const std::size_t n = by_disk.start.size() - 1;
  // Slice s begins at pairs·s/k (WorkerTeam::slice_begin).
  std::vector<std::size_t> begin(static_cast<std::size_t>(k) + 1);
  for (int s = 0; s <= k; ++s)
    begin[static_cast<std::size_t>(s)] =
        pairs * static_cast<std::size_t>(s) / static_cast<std::size_t>(k);
  auto slice_of = [&](std::int32_t code) {
    const auto p = static_cast<std::size_t>(code >> 1);
    return static_cast<std::int16_t>(std::upper_bound(begin.begin(), begin.end(), p) -
                                     begin.begin() - 1);
  };
  owner.assign(n, deferred);
  for (std::size_t d = 0; d < n; ++d) {
    const auto b = static_cast<std::size_t>(by_disk.start[d]);
    const auto e = static_cast<std::size_t>(by_disk.start[d + 1]);
    if (b == e) continue;
    // Entries are in pair order: the first and the last span them all.
    const auto s = slice_of(by_disk.entry[b]);
    if (s == slice_of(by_disk.entry[e - 1])) owner[d] = s;
  }
  // By the line of each of a disk's two force doubles: an array aligned to 8 bytes only lets a
  // disk straddle two lines, and it must be checked against the disks of both.
  defer_shared_lines(owner, f, 2);
  defer_shared_lines(owner, f + 1, 2);
  if (t != nullptr) defer_shared_lines(owner, t, 1);
  deferred_disks.clear();
  for (std::size_t d = 0; d < n; ++d)
    if (owner[d] == deferred && by_disk.start[d] != by_disk.start[d + 1])
      deferred_disks.push_back(static_cast<std::int32_t>(d));
  pairs_version = version;
  slices = k;
  force = f;
  torque = t;
}

}  // namespace sandpile
