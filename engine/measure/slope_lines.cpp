#include "engine/measure/slope_lines.hpp"

#include <cmath>

namespace sandpile {

void add_slope_lines(PileSnapshot& snapshot, const SurfaceProfile& profile,
                     const PileSlope& slope) {
  auto add = [&](const HalfSlope& half, double sign) {
    if (!(half.height_m > 0) || !(half.eq13_deg > 0)) return;
    const double base = half.height_m / std::tan(half.eq13_deg * M_PI / 180);
    snapshot.slope_lines.push_back({profile.axis_x_m, profile.axis_x_m + sign * base,
                                    profile.base_y_m + half.height_m, profile.base_y_m});
  };
  add(slope.left, -1);
  add(slope.right, 1);
}

PileSnapshot snapshot_with_slopes(const Runner& runner, const DropMeasurement& measure) {
  PileSnapshot s = runner.snapshot();
  add_slope_lines(s, measure.last_profile(), measure.last_slope());
  return s;
}

}  // namespace sandpile
