#include "analysis/trajectory_error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace sandpile::analysis {

Result<double> trajectory_rms_deviation(std::span<const PositionSample> run,
                                        std::span<const PositionSample> reference) {
  if (run.empty() || run.size() != reference.size())
    return AnalysisError{fmt::format("trajectory samples: {} in the run, {} in the reference",
                                     run.size(), reference.size())};
  double squares = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < run.size(); ++k) {
    const PositionSample &a = run[k], &b = reference[k];
    // Instants agree to rounding: both are run.until · k / samples.
    if (std::abs(a.time_s - b.time_s) > 1e-12 * std::max(1.0, std::abs(b.time_s)) ||
        a.x_m.size() != b.x_m.size() || a.y_m.size() != a.x_m.size() ||
        b.y_m.size() != b.x_m.size())
      return AnalysisError{fmt::format(
          "trajectory sample {}: t = {:.9g} s with {} disks against t = {:.9g} s with {} disks "
          "in the reference",
          k + 1, a.time_s, a.x_m.size(), b.time_s, b.x_m.size())};
    for (std::size_t i = 0; i < a.x_m.size(); ++i) {
      const double dx = a.x_m[i] - b.x_m[i], dy = a.y_m[i] - b.y_m[i];
      squares += dx * dx + dy * dy;
      ++count;
    }
  }
  if (count == 0) return AnalysisError{"trajectory samples hold no disks"};
  return std::sqrt(squares / static_cast<double>(count));
}

}  // namespace sandpile::analysis
