// A per-disk loop that checks overlaps (OverlapGuard), shared out among a team's threads: each
// slice checks against its own copy of the guard, and the first trip in disk order is kept, as
// the serial loop keeps it.
#pragma once

#include <vector>

#include "engine/effects/pair_laws.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/state/disk_range.hpp"

namespace sandpile {

// body(range or slice, guard) runs the loop over the disks it is given.
template <class Range, class Body>
void for_guarded_slices(WorkerTeam& team, const Range& range, OverlapGuard& guard, Body&& body) {
  if (!team.shares(range.size())) {
    body(range, guard);
    return;
  }
  std::vector<OverlapGuard> guards(static_cast<std::size_t>(team.size()), guard);
  team.run(range.size(), [&](std::size_t b, std::size_t e, int s) {
    body(slice_of(range, b, e), guards[static_cast<std::size_t>(s)]);
  });
  for (const auto& g : guards)
    if (g.tripped && !guard.tripped) guard = g;
}

}  // namespace sandpile
