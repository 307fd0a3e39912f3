// Measures of the heap after a drop event (SPEC 5): mass and centre of mass, and the slope of
// each half-pile by Eq. 11–13 and by a straight-line fit of the flank of h(x).
#pragma once

#include <Eigen/Core>

#include "engine/measure/surface_profile.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile {

struct HeapMass {
  double mass_kg = 0;
  Eigen::Vector2d centre_m{0, 0};  // x relative to the drop axis, y above the platform base
};

// All grains in the system (lost grains have already been removed).
HeapMass heap_mass(const World& world, double axis_x_m, double base_y_m);

struct HalfSlope {
  double eq13_deg = 0;         // Eq. 13 with H from Eq. 11 and the half's centre of mass
  double fit_deg = 0;          // least-squares line through h(x) over the flank
  double extent_m = 0;         // x_max of Eq. 11
  double height_m = 0;         // H of Eq. 11
  double fit_intercept_m = 0;  // h of the fitted line at the axis
};

struct PileSlope {
  HalfSlope left, right;
  double mean_eq13_deg() const { return 0.5 * (left.eq13_deg + right.eq13_deg); }
  double mean_fit_deg() const { return 0.5 * (left.fit_deg + right.fit_deg); }
};

PileSlope pile_slope(const World& world, const SurfaceProfile& profile,
                     const MeasureParams& params);

}  // namespace sandpile
