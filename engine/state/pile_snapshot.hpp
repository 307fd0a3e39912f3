// A self-contained picture of the pile at one moment: what renderers, VTK writers and the
// result store's `snapshots` table need, decoupled from the engine's hot arrays. Grains are
// dropped on the axis x = 0 (drop_placement.hpp), so positions are measured from it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace sandpile {

// A slope line measured on one flank, drawn over the picture: y = y0 + tan(angle)·|x − x0|
// going outward from the drop axis.
struct SlopeLine {
  double x_from_m = 0, x_to_m = 0;  // extent of the drawn segment
  double y_from_m = 0, y_to_m = 0;
};

struct PileSnapshot {
  std::int64_t drop = 0;  // drop events completed when the snapshot was taken
  double time_s = 0;      // simulated time
  // Moving disks.
  std::vector<double> x_m, y_m, radius_m, vx_m_s, vy_m_s;
  std::vector<std::int32_t> grain;  // grain index of each disk
  std::vector<double> omega_rad_s;  // empty when the scene has no rotation
  // Fixed platform disks.
  std::vector<double> platform_x_m, platform_y_m, platform_radius_m;
  // Finite platform extent, when there is one.
  std::optional<double> platform_left_m, platform_right_m;
  std::vector<SlopeLine> slope_lines;
};

}  // namespace sandpile
