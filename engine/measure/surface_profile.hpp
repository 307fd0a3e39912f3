// The surface profile h(x) of the heap (SPEC 5): in bins along x, the height of the highest
// disk surface above the platform's mean top, measured outward from the drop axis.
#pragma once

#include <vector>

#include "engine/state/pile_snapshot.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct SurfaceProfile {
  double axis_x_m = 0;
  double bin_width_m = 0;
  double base_y_m = 0;  // heights are measured from here (mean platform top)
  // Bin k of the right half covers x − axis in [k w, (k+1) w); of the left half, the mirror.
  std::vector<double> right_m, left_m;  // h ≥ 0 per bin, outward from the axis

  // Extent of the heap on one side: end of the last occupied bin before the first gap of two
  // empty bins (a stray grain far out is not part of the pile).
  static std::size_t extent_bins(const std::vector<double>& h);
  double top_m() const;
};

SurfaceProfile surface_profile(const World& world, double axis_x_m, double bin_width_m);
// The same profile of a stored pile (its positions are measured from the drop axis, x = 0), so
// that the analysis reads stored heaps as the engine measured them.
SurfaceProfile surface_profile(const PileSnapshot& snapshot, double bin_width_m);

// The mean top of the platform disks (0 without a platform).
double platform_base(const World& world);

}  // namespace sandpile
