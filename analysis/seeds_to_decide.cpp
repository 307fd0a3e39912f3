// Seeds for 80 % power; the header gives the formulas.
#include "analysis/seeds_to_decide.hpp"

#include <cmath>

#include <gsl/gsl_cdf.h>

#include "analysis/few_seeds.hpp"

namespace sandpile::analysis {
namespace {

// dof(n): the degrees of freedom of the interval from n values (a side).
template <class Dof>
std::optional<std::size_t> smallest_n(double delta, double sd, Dof dof) {
  if (!(delta > 0) || !std::isfinite(sd) || !(sd >= 0)) return std::nullopt;
  if (sd == 0) return std::size_t{2};
  for (std::size_t n = 2; n <= max_seeds; ++n) {
    const double d = dof(static_cast<double>(n));
    const double needed = t_quantile(0.975, d) + t_quantile(decision_power, d);
    if (delta * std::sqrt(static_cast<double>(n)) / sd >= needed) return n;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::size_t> pairs_to_decide(double delta, double sd) {
  return smallest_n(delta, sd, [](double n) { return n - 1; });
}

std::optional<std::size_t> seeds_each_to_decide(double delta, double sd_a, double sd_b) {
  return smallest_n(delta, std::hypot(sd_a, sd_b), [](double n) { return 2 * (n - 1); });
}

double lack_of_fit_power(double lambda, double d1, double d2, double alpha) {
  if (!(lambda >= 0) || !(d1 > 0) || !(d2 > 0)) return std::nan("");
  const double critical = gsl_cdf_fdist_Qinv(alpha, d1, d2);
  const double nu = (d1 + lambda) * (d1 + lambda) / (d1 + 2 * lambda);
  return gsl_cdf_fdist_Q(critical * d1 / (d1 + lambda), nu, d2);
}

std::optional<std::size_t> seeds_to_reject_line(double f_statistic, std::size_t groups,
                                                std::size_t seeds_per_group, double alpha) {
  if (!(f_statistic > 1) || groups < 3 || seeds_per_group < 2) return std::nullopt;
  const double d1 = static_cast<double>(groups - 2);
  const double lambda_measured = d1 * (f_statistic - 1);
  for (std::size_t k = 2; k <= max_seeds; ++k) {
    const double lambda = lambda_measured * static_cast<double>(k) / seeds_per_group;
    const double d2 = static_cast<double>(groups * (k - 1));
    if (lack_of_fit_power(lambda, d1, d2, alpha) >= decision_power) return k;
  }
  return std::nullopt;
}

}  // namespace sandpile::analysis
