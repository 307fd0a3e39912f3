#include "engine/measure/surface_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sandpile {

namespace {

double mean(const std::vector<double>& values) {
  if (values.empty()) return 0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

// x(k), y(k) and r(k) of disk k of n: one loop for the engine's world and for a stored pile.
template <class X, class Y, class R>
SurfaceProfile profile_of(std::int32_t n, X x, Y y, R radius, double axis_x_m, double bin_width_m,
                          double base_y_m) {
  SurfaceProfile p;
  p.axis_x_m = axis_x_m;
  p.bin_width_m = bin_width_m;
  p.base_y_m = base_y_m;
  double reach = 0;
  for (std::int32_t k = 0; k < n; ++k)
    reach = std::max(reach, std::abs(x(k) - axis_x_m) + radius(k));
  const auto bins = static_cast<std::size_t>(std::ceil(reach / bin_width_m)) + 1;
  p.right_m.assign(bins, 0.0);
  p.left_m.assign(bins, 0.0);
  // Each disk raises the bins whose centres it covers to the height of its upper surface.
  for (std::int32_t k = 0; k < n; ++k) {
    const double u = x(k) - axis_x_m, h = y(k), r = radius(k);
    const auto first = static_cast<long>(std::floor((u - r) / bin_width_m));
    const auto last = static_cast<long>(std::floor((u + r) / bin_width_m));
    for (long b = first; b <= last; ++b) {
      const double centre = (static_cast<double>(b) + 0.5) * bin_width_m;
      const double dx = centre - u;
      if (dx * dx > r * r) continue;
      const double top = h + std::sqrt(r * r - dx * dx) - p.base_y_m;
      if (top <= 0) continue;
      auto& side = b >= 0 ? p.right_m : p.left_m;
      const auto idx = static_cast<std::size_t>(b >= 0 ? b : -b - 1);
      if (idx < side.size()) side[idx] = std::max(side[idx], top);
    }
  }
  return p;
}

}  // namespace

double platform_base(const World& world) {
  if (!world.platform || world.platform->size() == 0) return 0;
  return mean(world.platform->radius());
}

std::size_t SurfaceProfile::extent_bins(const std::vector<double>& h) {
  std::size_t end = 0, gap = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (h[k] > 0) {
      end = k + 1;
      gap = 0;
    } else if (++gap >= 2 && end > 0) {
      break;
    }
  }
  return end;
}

double SurfaceProfile::top_m() const {
  double top = 0;
  for (double h : right_m) top = std::max(top, h);
  for (double h : left_m) top = std::max(top, h);
  return top;
}

SurfaceProfile surface_profile(const World& world, double axis_x_m, double bin_width_m) {
  const auto& d = world.disks;
  return profile_of(
      d.size(), [&](std::int32_t k) { return d.position(0, k); },
      [&](std::int32_t k) { return d.position(1, k); }, [&](std::int32_t k) { return d.radius[k]; },
      axis_x_m, bin_width_m, platform_base(world));
}

SurfaceProfile surface_profile(const PileSnapshot& s, double bin_width_m) {
  const auto at = [](const std::vector<double>& v) {
    return [&v](std::int32_t k) { return v[static_cast<std::size_t>(k)]; };
  };
  return profile_of(static_cast<std::int32_t>(s.x_m.size()), at(s.x_m), at(s.y_m), at(s.radius_m),
                    0.0, bin_width_m, mean(s.platform_radius_m));
}

}  // namespace sandpile
