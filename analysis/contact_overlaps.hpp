// How far the grains of a stored pile overlap: what a softer contact costs in fidelity. The
// deepest static overlaps are at the base under the peak, which carries the weight of the
// whole column above it; a softer material (issue 23, part 5) deepens them as 1/Y.
#pragma once

#include <cstddef>

#include "engine/state/pile_snapshot.hpp"

namespace sandpile::analysis {

struct OverlapStats {
  std::size_t contacts = 0;
  double mean = 0, largest = 0;  // δ over the smaller radius of the pair
};

struct PileOverlaps {
  OverlapStats all;   // every touching pair of disks of different grains, and disk–platform
  OverlapStats base;  // those whose midpoint is within one grain size of the platform top and
                      // within the middle half of the heap's extent, under the peak
};

// bin_width_m: the surface profile's bin, which also sets the grain size (twice the bin, as
// measurement_bin_width returns it).
PileOverlaps pile_overlaps(const PileSnapshot& snapshot, double bin_width_m);

}  // namespace sandpile::analysis
