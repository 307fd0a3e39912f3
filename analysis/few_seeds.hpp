// Statistics of a handful of piles: the report's errors rest on five to eight seeds, where the
// normal 1.96 claims far too much (t(4) is 2.78). Paired differences when both values come from
// the same piles (Φ of one pile at two sizes, two integrators on the same seed), whose
// pile-to-pile spread then cancels; and the interval a single new pile would fall in, which is
// what one run of the paper is to be compared with.
#pragma once

#include <cstddef>
#include <span>

#include "analysis/linear_fit.hpp"

namespace sandpile::analysis {

// The two-sided 95 % quantile of Student's t on dof degrees of freedom (gsl_cdf_tdist_Pinv);
// dof may be fractional (Welch). NaN for dof ≤ 0 or NaN.
double t_quantile95(double dof);
// The one-sided quantile t_p(dof) for 0 < p < 1.
double t_quantile(double p, double dof);

// σ scaled so that the normal rule "± 1.96·σ" gives the Student-t 95 % interval: a standard
// error from k seeds enters a 2σ test as se·t95(k − 1)/1.96. NaN without a degree of freedom.
double t_scaled_sigma(double standard_error, double dof);

struct PairedDifference {
  std::size_t pairs = 0;
  double mean = 0;   // mean of a_i − b_i
  double sd = 0;     // sample sd of the differences
  double error = 0;  // sd/√pairs
  double dof = 0;    // pairs − 1
  Interval ci95{};   // mean ± t95(dof)·error
};

// a[i] and b[i] from the same pile. Throws std::invalid_argument for unequal lengths or fewer
// than two pairs.
PairedDifference paired_difference(std::span<const double> a, std::span<const double> b);

struct Sample {
  std::size_t n = 0;
  double mean = 0, sd = 0, error = 0;  // error = sd/√n
  Interval ci95{};                     // of the mean, t on n − 1
  Interval prediction95{};             // for one more pile: mean ± t95(n − 1)·sd·√(1 + 1/n)
};

// Throws std::invalid_argument for fewer than two values.
Sample sample_of(std::span<const double> values);

}  // namespace sandpile::analysis
