// Geometry of the five-disk grain, in one place: the centre disk that touches the corners
// (Eq. 1), the shape value S(L/r) with its two inverse branches (Eq. 14–16), and the density
// rule that keeps the grain mass fixed as L/r changes (Eq. 17 as corrected in SPEC 8.4). The
// grain builder, the study expansion and the analysis all use these.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>

namespace sandpile {

// Centre disk radius that just touches the corners (Eq. 1): r_m = L/√2 − r, same unit as L.
inline double centre_radius(double side_m, double corner_radius_m) {
  return side_m / std::sqrt(2.0) - corner_radius_m;
}

// The ratio a = L/r of corner spacing L to corner radius r. a >= 2 keeps corner disks apart.
inline constexpr double min_shape_ratio = 2.0;

// a_Sm = 2/(1/√2 − 1/2) ≈ 9.657: where the two arguments of the max in Eq. 15 cross and S peaks.
inline constexpr double shape_peak_ratio = 2.0 / (1.0 / std::numbers::sqrt2 - 0.5);

// Which side of the peak a ratio lies on; every S < S_m belongs to one grain on each side.
enum class ShapeBranch {
  lower,  // 2 <= a <= a_Sm: R_min is set by the edge disks (a/2 + 1), squarer as a grows
  upper,  // a >= a_Sm: R_min is set by the centre disk (a/√2 − 1), rounder as a grows
};

struct ConvexCoverRadii {
  double r_min;  // Eq. 15, in units of the corner radius r
  double r_max;  // Eq. 16, in units of r
};

ConvexCoverRadii convex_cover_radii(double ratio);  // Eq. 15–16; throws for ratio < 2
double shape_value(double ratio);                   // Eq. 14: S = 1 − R_min/R_max
double shape_peak_value();                          // S_m = S(a_Sm) ≈ 0.2555
ShapeBranch shape_branch(double ratio);             // a_Sm itself counts as lower

// The ratio on the given branch with shape value S, or nothing when no grain has it: the
// lower branch covers S(2) = 0.1716 <= S <= S_m, the upper branch 0 < S <= S_m.
std::optional<double> ratio_for_shape(double shape, ShapeBranch branch);

// Total disk area of one grain, 4πr² + πr_m² with r = L/a and r_m from Eq. 1, in the square of
// the unit of L (m² for L in m).
double grain_disk_area(double ratio, double corner_spacing);

// ρ(a) = ρ0·A(a0)/A(a) at fixed L: the density that gives a grain of ratio a the mass a grain
// of ratio a0 has at density ρ0 (Eq. 17 as corrected in SPEC 8.4). Same unit as ρ0.
double density_for_constant_mass(double reference_density, double reference_ratio, double ratio);

}  // namespace sandpile
