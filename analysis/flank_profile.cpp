#include "analysis/flank_profile.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/linear_fit.hpp"

namespace sandpile::analysis {
namespace {

std::vector<double> pieces_of(const std::vector<double>& h, double bin_width_m,
                              std::span<const double> edges) {
  const auto extent = static_cast<double>(SurfaceProfile::extent_bins(h));
  std::vector<double> angles;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    std::vector<double> x, y;
    for (std::size_t k = 0; k < h.size(); ++k) {
      const auto bin = static_cast<double>(k);
      if (bin < edges[i] * extent || bin >= edges[i + 1] * extent) continue;
      x.push_back((bin + 0.5) * bin_width_m), y.push_back(h[k]);
    }
    if (x.size() < 3) {
      angles.push_back(std::nan(""));
      continue;
    }
    angles.push_back(std::atan(-fit_line(x, y).slope) * 180 / M_PI);
  }
  return angles;
}

}  // namespace

FlankPieces flank_pieces(const SurfaceProfile& profile, std::span<const double> edges) {
  return {pieces_of(profile.left_m, profile.bin_width_m, edges),
          pieces_of(profile.right_m, profile.bin_width_m, edges)};
}

double measurement_bin_width(const PileSnapshot& snapshot) {
  // Disks of one grain are stored one after another (snapshot_of keeps the world's order).
  double sum = 0;
  std::size_t grains = 0;
  const auto& g = snapshot.grain;
  for (std::size_t first = 0; first < g.size();) {
    std::size_t end = first;
    while (end < g.size() && g[end] == g[first]) ++end;
    double size = 2 * snapshot.radius_m[first];
    if (end - first > 1) {
      double diagonal = 0;
      for (std::size_t a = first; a < end; ++a)
        for (std::size_t b = a + 1; b < end; ++b)
          diagonal = std::max(diagonal, std::hypot(snapshot.x_m[a] - snapshot.x_m[b],
                                                   snapshot.y_m[a] - snapshot.y_m[b]));
      size = diagonal / std::sqrt(2.0);
    }
    sum += size, ++grains, first = end;
  }
  return grains == 0 ? std::nan("") : 0.5 * sum / static_cast<double>(grains);
}

}  // namespace sandpile::analysis
