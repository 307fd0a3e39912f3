// The slope against the shape value S (Fig. 11): one point per parameter set, a weighted straight
// line Φ = a·S + b per branch of S(L/r) and over both, and the comparison with the paper's
// a ≈ 130° (SPEC 6).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "analysis/linear_fit.hpp"
#include "engine/state/grain_geometry.hpp"

namespace sandpile::analysis::db {

inline constexpr double paper_shape_slope_deg = 130.0;  // Φ ≈ 130·S + const, section 3.3

struct ShapePoint {
  double l_over_r = 0;
  double shape = 0;      // S(L/r), Eq. 14
  double slope_deg = 0;  // ensemble mean Φ of the parameter set
  double error_deg = 0;  // its standard error (weights 1/error²)
  ShapeBranch branch = ShapeBranch::lower;
};

struct ShapeLine {
  std::size_t points = 0;
  std::optional<LinearFit> fit;  // none for fewer than 3 points or a single S value
  // (a − 130)/se(a), and whether 130 lies in the 95 % interval of a.
  double paper_deviation_sigma = 0;
  bool paper_in_ci95 = false;
};

struct ShapeFits {
  ShapeLine lower, upper, combined;
};

// Weights 1/error² as relative weights: the covariance is scaled by χ²/dof and the intervals are
// Student t, because the scatter of the sets about a straight line is part of the question and
// the per-set errors alone would understate it. Throws std::invalid_argument for an error that
// is not finite and positive.
ShapeFits fit_slope_against_shape(std::span<const ShapePoint> points);

}  // namespace sandpile::analysis::db
