// The statistics of the slope Φ against the number of grains dropped (Fig. 3): per run the mean
// after a transient with an error that respects the drop-to-drop correlation, and the trend
// dΦ/dN with an interval, so "Φ does not depend on N" is a number with an error; per parameter
// set the same over seeds, whose scatter is the honest error.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "analysis/linear_fit.hpp"

namespace sandpile::analysis::db {

inline constexpr double no_value = std::numeric_limits<double>::quiet_NaN();

// dΦ/dN in degrees per grain dropped.
struct Trend {
  double slope = no_value;
  double error = no_value;            // standard error
  Interval ci95{no_value, no_value};  // 95 % interval
  double dof = no_value;  // degrees of freedom of the Student-t interval (effective points − 2, or
                          // seeds − 1)
  bool consistent_with_zero() const { return ci95.low <= 0 && 0 <= ci95.high; }
};

struct SeriesSlope {
  std::size_t drops = 0;       // rows of the run
  std::size_t first_used = 0;  // 0-based index of the first drop after the transient
  std::size_t used = 0;        // finite Φ values after the transient
  double mean = no_value;      // deg
  double sem = no_value;       // deg; NaN when the series is too short to estimate it
  std::string
      sem_method;  // "blocking", "blocking (no plateau: lower bound)", "tau_int", "too short"
  Trend trend{};   // NaN fields for fewer than 3 points
};

// drop[i], slope_deg[i]: drop index and Φ of the i-th drop event in order. The transient is the
// first floor(transient_fraction·drops) events (0 <= fraction < 1); NaN values after it are left
// out. The error of the mean is Flyvbjerg–Petersen blocking for >= 32 values, Sokal's τ_int for
// >= 8. The trend is least squares over the post-transient part, its error scaled by
// sqrt(2τ_int) of the residuals (the autocorrelation of Φ would otherwise make the interval far
// too narrow), with a Student-t interval on n/(2τ_int) − 2 degrees of freedom.
SeriesSlope analyse_slope_series(std::span<const double> drop, std::span<const double> slope_deg,
                                 double transient_fraction);

struct EnsembleSlope {
  std::size_t runs = 0;
  double mean = no_value;        // mean of the runs' means, deg
  double seed_sd = no_value;     // sample standard deviation of the runs' means (NaN for one run)
  double seed_sem = no_value;    // seed_sd/√runs: the error of mean from independent seeds
  double within_sem = no_value;  // √(Σ sem_i²)/runs: the same error from within-run blocking
  Trend
      trend{};  // mean of the runs' trends; over seeds sd/√runs with t(runs − 1); one run: its own
};

EnsembleSlope combine_seeds(std::span<const SeriesSlope> runs);

// The error of a set's mean: the larger of the seed standard error and the within-run one. With
// two or three seeds the seed estimate alone has one or two degrees of freedom and can come out
// accidentally tiny, and a tiny error would carry a weighted fit on its own. One seed: the
// within-run error. NaN when neither is known.
double ensemble_error(const EnsembleSlope& s);

}  // namespace sandpile::analysis::db
