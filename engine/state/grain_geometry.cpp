// Eq. 14–17 of the paper, evaluated from the disk geometry of Eq. 1 rather than from the printed
// Eq. 17, whose second branch is garbled (SPEC 8.4); tests check both printed forms against it.
#include "engine/state/grain_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace sandpile {
namespace {

constexpr double inv_sqrt2 = 1.0 / std::numbers::sqrt2;

void require_ratio(double ratio) {
  if (!(ratio >= min_shape_ratio) || !std::isfinite(ratio))
    throw std::invalid_argument(fmt::format("shape ratio L/r = {} must be finite and >= 2", ratio));
}

}  // namespace

ConvexCoverRadii convex_cover_radii(double ratio) {
  require_ratio(ratio);
  return {std::max(inv_sqrt2 * ratio - 1.0, 0.5 * ratio + 1.0), inv_sqrt2 * ratio + 1.0};
}

double shape_value(double ratio) {
  const auto radii = convex_cover_radii(ratio);
  return 1.0 - radii.r_min / radii.r_max;
}

double shape_peak_value() {
  return shape_value(shape_peak_ratio);
}

ShapeBranch shape_branch(double ratio) {
  require_ratio(ratio);
  return ratio <= shape_peak_ratio ? ShapeBranch::lower : ShapeBranch::upper;
}

std::optional<double> ratio_for_shape(double shape, ShapeBranch branch) {
  const double peak = shape_peak_value();
  // The peak is computed in floating point; a caller handing back S(a_Sm) must get a_Sm.
  constexpr double slack = 1e-12;
  if (!std::isfinite(shape) || shape <= 0.0 || shape > peak + slack) return std::nullopt;
  shape = std::min(shape, peak);
  if (branch == ShapeBranch::upper) {
    // S = 1 − (a/√2 − 1)/(a/√2 + 1) = 2/(a/√2 + 1)  ⇒  a = √2·(2 − S)/S
    return std::max(std::numbers::sqrt2 * (2.0 - shape) / shape, shape_peak_ratio);
  }
  if (shape < shape_value(min_shape_ratio) - slack) return std::nullopt;
  // S = a·(1/√2 − 1/2)/(a/√2 + 1)  ⇒  a = S/(1/√2 − 1/2 − S/√2)
  const double ratio = shape / (inv_sqrt2 - 0.5 - inv_sqrt2 * shape);
  return std::clamp(ratio, min_shape_ratio, shape_peak_ratio);
}

double grain_disk_area(double ratio, double corner_spacing) {
  require_ratio(ratio);
  const double corner = corner_spacing / ratio;
  const double centre = centre_radius(corner_spacing, corner);
  return std::numbers::pi * (4.0 * corner * corner + centre * centre);
}

double density_for_constant_mass(double reference_density, double reference_ratio, double ratio) {
  // L cancels in the ratio of areas; any positive spacing gives the same result.
  return reference_density * grain_disk_area(reference_ratio, 1.0) / grain_disk_area(ratio, 1.0);
}

}  // namespace sandpile
