#include "analysis/two_sample.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

namespace sandpile::analysis {

MeanDifference welch_difference(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2)
    throw std::invalid_argument("welch_difference: needs at least two values per sample");
  const double mean_a = gsl_stats_mean(a.data(), 1, a.size());
  const double mean_b = gsl_stats_mean(b.data(), 1, b.size());
  const double va = gsl_stats_variance_m(a.data(), 1, a.size(), mean_a) / double(a.size());
  const double vb = gsl_stats_variance_m(b.data(), 1, b.size(), mean_b) / double(b.size());
  MeanDifference d{mean_a - mean_b, std::sqrt(va + vb), 0, 1};
  if (d.error == 0) {
    d.dof = double(a.size() + b.size() - 2);
    d.p_value = d.difference == 0 ? 1.0 : 0.0;
    return d;
  }
  d.dof = (va + vb) * (va + vb) / (va * va / double(a.size() - 1) + vb * vb / double(b.size() - 1));
  d.p_value = 2 * gsl_cdf_tdist_Q(std::abs(d.difference) / d.error, d.dof);
  return d;
}

double kolmogorov_tail(double lambda) {
  // Below λ ≈ 0.2 the alternating series converges slowly, and Q is 1 to 1e-10 there.
  if (lambda < 0.2) return 1.0;
  double sum = 0, sign = 1;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += sign * term;
    if (term < 1e-17 * std::abs(sum)) break;
    sign = -sign;
  }
  return std::clamp(2 * sum, 0.0, 1.0);
}

KsTest ks_two_sample(std::span<const std::int64_t> a, std::span<const std::int64_t> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("ks_two_sample: an empty sample");
  std::vector<std::int64_t> sa(a.begin(), a.end()), sb(b.begin(), b.end());
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  // The empirical distributions only step at data values; compare them after each distinct one.
  double d = 0;
  std::size_t i = 0, j = 0;
  while (i < sa.size() || j < sb.size()) {
    const std::int64_t v = j == sb.size() || (i < sa.size() && sa[i] <= sb[j]) ? sa[i] : sb[j];
    while (i < sa.size() && sa[i] == v) ++i;
    while (j < sb.size() && sb[j] == v) ++j;
    d = std::max(d, std::abs(double(i) / double(sa.size()) - double(j) / double(sb.size())));
  }
  const double ne = double(sa.size()) * double(sb.size()) / double(sa.size() + sb.size());
  const double root = std::sqrt(ne);
  return {d, kolmogorov_tail((root + 0.12 + 0.11 / root) * d)};
}

double rate_ratio_p_value(std::size_t k_a, std::size_t n_a, std::size_t k_b, std::size_t n_b) {
  if (n_a == 0 || n_b == 0) throw std::invalid_argument("rate_ratio_p_value: an empty exposure");
  const auto total = static_cast<unsigned>(k_a + k_b);
  if (total == 0) return 1.0;
  const double p = double(n_a) / double(n_a + n_b);
  const auto k = static_cast<unsigned>(k_a);
  const double lower = gsl_cdf_binomial_P(k, p, total);
  const double upper = k == 0 ? 1.0 : gsl_cdf_binomial_Q(k - 1, p, total);
  return std::min(1.0, 2 * std::min(lower, upper));
}

}  // namespace sandpile::analysis
