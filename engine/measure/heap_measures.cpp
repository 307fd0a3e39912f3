#include "engine/measure/heap_measures.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>

namespace sandpile {

HeapMass heap_mass(const World& world, double axis_x_m, double base_y_m) {
  HeapMass h;
  const auto& d = world.disks;
  if (d.size() == 0) return h;
  h.mass_kg = d.mass.sum();
  h.centre_m = (d.position * d.mass.matrix()) / h.mass_kg;
  h.centre_m -= Eigen::Vector2d{axis_x_m, base_y_m};
  return h;
}

namespace {

// One half-pile: h outward from the axis, and the disks whose outward distance u lies in
// [0, extent] on this side (sign +1 right, −1 left).
HalfSlope half_slope(const World& world, const std::vector<double>& h, const SurfaceProfile& p,
                     double sign, const MeasureParams& params) {
  HalfSlope s;
  const auto n = SurfaceProfile::extent_bins(h);
  if (n < 2) return s;
  const double w = p.bin_width_m;
  s.extent_m = static_cast<double>(n) * w;
  double area = 0;
  for (std::size_t k = 0; k < n; ++k) area += h[k] * w;
  s.height_m = 2 * area / s.extent_m;  // Eq. 11

  // Centre of mass of the half: the disks between the axis and the toe.
  const auto& d = world.disks;
  double m = 0, mx = 0, my = 0;
  for (std::int32_t k = 0; k < d.size(); ++k) {
    const double u = sign * (d.position(0, k) - p.axis_x_m);
    if (u < 0 || u > s.extent_m) continue;
    m += d.mass[k];
    mx += d.mass[k] * u;
    my += d.mass[k] * (d.position(1, k) - p.base_y_m);
  }
  if (m > 0 && mx > 0)
    s.eq13_deg = std::atan((s.height_m - my / m) / (2 * mx / m)) * 180 / M_PI;  // Eq. 13

  // Flank fit: drop the top and the toe, fit the rest.
  const auto first =
      static_cast<std::size_t>(std::floor(params.flank_top_fraction * static_cast<double>(n)));
  const auto last =
      static_cast<std::size_t>(std::ceil((1 - params.flank_toe_fraction) * static_cast<double>(n)));
  std::vector<double> xs, ys;
  for (std::size_t k = first; k < last && k < n; ++k) {
    xs.push_back((static_cast<double>(k) + 0.5) * w);
    ys.push_back(h[k]);
  }
  if (xs.size() >= 2) {
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(xs.data(), 1, ys.data(), 1, xs.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    s.fit_deg = std::atan(-c1) * 180 / M_PI;
    s.fit_intercept_m = c0;
  }
  return s;
}

}  // namespace

PileSlope pile_slope(const World& world, const SurfaceProfile& profile,
                     const MeasureParams& params) {
  return {half_slope(world, profile.left_m, profile, -1, params),
          half_slope(world, profile.right_m, profile, 1, params)};
}

}  // namespace sandpile
