// Does a straight line describe points that each are the mean of a few seeds? The lack-of-fit
// F test: the scatter of the group means about the least-squares line (c − 2 degrees of
// freedom) against the scatter of the seeds within each group, pooled over the groups (N − c).
// A χ² test with each point's own standard error would rest each weight on four degrees of
// freedom; the pooled within-group variance rests on N − c (36 for nine shapes of five seeds).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/linear_fit.hpp"

namespace sandpile::analysis {

struct Group {
  double x = 0;
  std::vector<double> values;  // one per seed
};

struct LackOfFit {
  std::size_t groups = 0, values = 0;
  double lack_ss = 0;      // Σ n_i (ȳ_i − ŷ(x_i))²
  double pure_ss = 0;      // Σ_i Σ_j (y_ij − ȳ_i)²
  double pooled_sd = 0;    // √(pure_ss/(N − c)), the seed spread pooled over the groups
  double df_lack = 0;      // c − 2
  double df_pure = 0;      // N − c
  double f_statistic = 0;  // (lack_ss/df_lack)/(pure_ss/df_pure)
  double p_value = 1;      // gsl_cdf_fdist_Q
  LinearFit line;          // ordinary least squares over all values
};

// Throws std::invalid_argument for fewer than three groups (distinct x), a group without
// values, or no replicate anywhere (N = c).
LackOfFit lack_of_fit(std::span<const Group> groups);

}  // namespace sandpile::analysis
