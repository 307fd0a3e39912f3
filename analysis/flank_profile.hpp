// The slope of a heap's flank piece by piece: a straight line through the surface profile h(x)
// over each stretch of the half-base, so that a flank that is flatter everywhere can be told
// from one with a flat toe or a rounded top (the Eq. 13 slope and the flank fit give one number
// per half and cannot tell them apart).
#pragma once

#include <span>
#include <vector>

#include "engine/measure/surface_profile.hpp"

namespace sandpile::analysis {

// Edges of the stretches as fractions of the half-base, from the drop axis outward: {0, 0.2,
// 0.4} gives the stretches [0, 0.2) and [0.2, 0.4) of SurfaceProfile::extent_bins. A stretch
// of fewer than 3 bins gives NaN.
struct FlankPieces {
  std::vector<double> left_deg, right_deg;  // one angle per stretch, positive going down
};
FlankPieces flank_pieces(const SurfaceProfile& profile, std::span<const double> edges);

// Half the mean grain size of a stored pile, the bin width the engine's measurement uses
// (DropMeasurement): the side L of a composite grain (its corner disks' diagonal over √2, which
// its springs hold to a part in 10⁴), the diameter of a round one. NaN for an empty pile.
double measurement_bin_width(const PileSnapshot& snapshot);

}  // namespace sandpile::analysis
