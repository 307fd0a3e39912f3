#include "analysis/contact_overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/measure/surface_profile.hpp"

namespace sandpile::analysis {
namespace {

struct Accumulator {
  OverlapStats stats;
  double sum = 0;
  void add(double fraction) {
    ++stats.contacts, sum += fraction, stats.largest = std::max(stats.largest, fraction);
  }
  OverlapStats done() const {
    OverlapStats s = stats;
    s.mean = s.contacts > 0 ? sum / static_cast<double>(s.contacts) : std::nan("");
    return s;
  }
};

}  // namespace

PileOverlaps pile_overlaps(const PileSnapshot& s, double bin_width_m) {
  const SurfaceProfile profile = surface_profile(s, bin_width_m);
  const double half_extent = 0.5 * bin_width_m *
                             static_cast<double>(SurfaceProfile::extent_bins(profile.left_m) +
                                                 SurfaceProfile::extent_bins(profile.right_m));
  const double base_top = profile.base_y_m + 2 * bin_width_m;  // one grain size
  Accumulator all, base;
  const auto touch = [&](double x, double y, double r, double xo, double yo, double ro) {
    const double overlap = r + ro - std::hypot(x - xo, y - yo);
    if (overlap <= 0) return;
    const double fraction = overlap / std::min(r, ro);
    all.add(fraction);
    const double mx = 0.5 * (x + xo), my = 0.5 * (y + yo);
    if (my < base_top && std::abs(mx) < 0.5 * half_extent) base.add(fraction);
  };
  const std::size_t n = s.x_m.size();
  // Disks sorted by x, so that each pair is looked at only within reach of the largest radius.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.x_m[a] < s.x_m[b]; });
  double largest_r = 0;
  for (double r : s.radius_m) largest_r = std::max(largest_r, r);
  for (double r : s.platform_radius_m) largest_r = std::max(largest_r, r);
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < n && s.x_m[order[b]] - s.x_m[i] < 2 * largest_r; ++b) {
      const std::size_t j = order[b];
      if (s.grain[i] == s.grain[j]) continue;  // held by springs, not by contact
      touch(s.x_m[i], s.y_m[i], s.radius_m[i], s.x_m[j], s.y_m[j], s.radius_m[j]);
    }
    for (std::size_t p = 0; p < s.platform_x_m.size(); ++p)
      if (std::abs(s.platform_x_m[p] - s.x_m[i]) < 2 * largest_r)
        touch(s.x_m[i], s.y_m[i], s.radius_m[i], s.platform_x_m[p], s.platform_y_m[p],
              s.platform_radius_m[p]);
  }
  return {all.done(), base.done()};
}

}  // namespace sandpile::analysis
