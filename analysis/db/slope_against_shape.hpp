// The points of Fig. 11, computed once for `analyze shape` and `reproduce`: one per parameter
// set of composite grains (L/r, S, branch, the mean Φ over seeds and its error), the round-grain
// sets as the reference line, the weighted fits Φ = a·S + b, and the sets that had to be left out.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/db/shape_fit.hpp"
#include "analysis/db/slope_ensemble.hpp"
#include "analysis/plot.hpp"
#include "analysis/result.hpp"

namespace sandpile::analysis::db {

struct ShapeSet {
  std::size_t set = 0;   // index into SlopeEnsembles::sets
  std::size_t runs = 0;  // seeds
  ShapePoint point;      // for round grains, shape and branch are unused
};

// A set with no usable error of Φ (one seed with too few drops for blocking, or identical
// values): a weighted fit has no weight for it, so it is named here instead of drawn.
struct LeftOutSet {
  std::size_t set = 0;
  bool round = false;
  double l_over_r = 0;
  std::string run_id;  // the set's first run
};

struct SlopeAgainstShape {
  std::vector<ShapeSet> composite, round;
  std::vector<LeftOutSet> left_out;
  double round_mean_deg = no_value;        // inverse-variance mean of the round-grain sets
  double round_error_deg = no_value;       // its standard error
  ShapeFits fits;                          // of the composite points
  std::vector<ShapePoint> points() const;  // the composite points alone
};

// Errors by ensemble_error (slope_statistics.hpp). Fails for a composite set with L/r < 2,
// which has no shape value.
Result<SlopeAgainstShape> slope_against_shape(const SlopeEnsembles& ensembles,
                                              SlopeEstimator estimator);

// Fig. 11 as `analyze shape` and `reproduce` draw it: the composite points with their error
// bars, one series per branch (lower, L/r <= 9.657, first), the weighted fits per branch and
// over both with their 95 % bands over the points' range of S, and the round-grain mean as a
// level line with its error band. `source` names the database and runs (describe_source).
PlotSpec shape_plot(const SlopeAgainstShape& figure, std::string title, const std::string& source);

}  // namespace sandpile::analysis::db
