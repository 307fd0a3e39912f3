// A hand-made pile for the render tests: a hexagonally packed triangle of 15 disks on a row of
// platform disks, a grain falling from above, slope lines over both flanks and platform ends.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "engine/state/pile_snapshot.hpp"

namespace sandpile::render::testing {

inline constexpr double disk_radius_m = 1e-3;
inline constexpr int heap_rows = 5;
inline constexpr int heap_disks = heap_rows * (heap_rows + 1) / 2;  // 15
inline constexpr int platform_disks = 21;                           // x = −20 … 20 mm
inline constexpr double falling_speed_m_s = 0.5;
inline constexpr std::size_t falling_disk = heap_disks;  // index of the falling grain's disk

inline PileSnapshot synthetic_pile() {
  constexpr double r = disk_radius_m;
  PileSnapshot s;
  s.drop = 16;
  s.time_s = 3.25;
  // Row k holds heap_rows − k touching disks, each resting in the dip of the row below.
  std::int32_t grain = 0;
  for (int k = 0; k < heap_rows; ++k) {
    for (int j = 0; j < heap_rows - k; ++j) {
      s.x_m.push_back((-(heap_rows - 1) + k + 2 * j) * r);
      s.y_m.push_back(2 * r + k * std::sqrt(3.0) * r);
      s.radius_m.push_back(r);
      s.vx_m_s.push_back(0);
      s.vy_m_s.push_back(0);
      s.grain.push_back(grain++);
    }
  }
  s.x_m.push_back(0.5 * r);
  s.y_m.push_back(15 * r);
  s.radius_m.push_back(r);
  s.vx_m_s.push_back(0);
  s.vy_m_s.push_back(-falling_speed_m_s);
  s.grain.push_back(grain++);

  for (int i = 0; i < platform_disks; ++i) {
    s.platform_x_m.push_back((2 * i - (platform_disks - 1)) * r);
    s.platform_y_m.push_back(0);
    s.platform_radius_m.push_back(r);
  }
  s.platform_left_m = -platform_disks * r;
  s.platform_right_m = platform_disks * r;

  // Tangent to the outer disks of each flank (60° for this packing): the line through their
  // centres moved one radius outward, from the bottom row to the top disk.
  const double top_y = 2 * r + (heap_rows - 1) * std::sqrt(3.0) * r;
  const double toe_x = (heap_rows - 1) * r;
  const double out_x = r * std::sin(std::numbers::pi / 3),
               out_y = r * std::cos(std::numbers::pi / 3);
  s.slope_lines.push_back({-toe_x - out_x, -out_x, 2 * r + out_y, top_y + out_y});
  s.slope_lines.push_back({toe_x + out_x, out_x, 2 * r + out_y, top_y + out_y});
  return s;
}

}  // namespace sandpile::render::testing
