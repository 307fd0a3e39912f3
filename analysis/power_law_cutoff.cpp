// The likelihood of the cutoff law is an exponential family in (−α, −λ) with the sufficient
// statistics (ln s, s), so its negative log-likelihood is convex in (α, λ): nested golden-section
// searches (λ inside, α outside) find the optimum without a starting guess.
#include "analysis/power_law_cutoff.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_gamma.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/hurwitz_zeta.hpp"

namespace sandpile::analysis {
namespace {

// Terms summed one by one before the integral takes over. The integral from the midpoint with
// its first Euler–Maclaurin correction, f'(K − ½)/24, leaves an error of the
// order of the third derivative of f at K over a thousand: below 1e-10 of the first term.
constexpr std::int64_t summed_terms = 256;
// The search ranges: exponents of avalanche tails lie well inside, and a rate of 5 per grain is
// a tail that ends at xmin.
constexpr double alpha_low = 0.0, alpha_high = 6.0, rate_high = 5.0;
constexpr int golden_steps = 64;

double golden_minimum(const std::function<double(double)>& f, double low, double high) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = low, b = high;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < golden_steps; ++i) {
    if (fc <= fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = f(d);
    }
  }
  // The convex objective may be smallest at a bound (λ = 0: no cutoff in the data).
  const double mid = 0.5 * (a + b);
  if (a == low && f(low) <= f(mid)) return low;
  return mid;
}

struct TailStatistics {
  double n = 0, mean_log = 0, mean_size = 0;
};

TailStatistics tail_statistics(const ValueCounts& data, std::size_t first) {
  TailStatistics t;
  for (std::size_t j = first; j < data.values.size(); ++j) {
    const double c = static_cast<double>(data.counts[j]);
    t.n += c;
    t.mean_size += c * static_cast<double>(data.values[j]);
  }
  t.mean_log = data.tail_log_sum[first] / t.n;
  t.mean_size /= t.n;
  return t;
}

// (−log-likelihood)/n.
double objective(const TailStatistics& t, double alpha, double rate, std::int64_t xmin) {
  return log_cutoff_norm(alpha, rate, xmin) + alpha * t.mean_log + rate * t.mean_size;
}

}  // namespace

double log_cutoff_norm(double alpha, double rate, std::int64_t xmin) {
  if (rate < 0 || xmin < 1) return INFINITY;
  const double first =
      -alpha * std::log(static_cast<double>(xmin)) - rate * static_cast<double>(xmin);
  double sum = 0;
  for (std::int64_t s = xmin; s < xmin + summed_terms; ++s) {
    const double x = static_cast<double>(s);
    sum += std::exp(-alpha * std::log(x) - rate * x - first);
  }
  const double from = static_cast<double>(xmin + summed_terms) - 0.5;
  const double edge = std::exp(-alpha * std::log(from) - rate * from - first);
  double tail = -edge * (alpha / from + rate) / 24;
  if (rate == 0) {
    if (alpha <= 1) return INFINITY;
    tail += std::exp((1 - alpha) * std::log(from) - first) / (alpha - 1);
  } else if (rate * from < 600) {
    // ∫_from^∞ x^−α e^{−λx} dx = λ^{α−1} Γ(1 − α, λ·from).
    gsl_sf_result g;
    if (gsl_sf_gamma_inc_e(1 - alpha, rate * from, &g) == GSL_SUCCESS)
      tail += std::exp((alpha - 1) * std::log(rate) - first) * g.val;
  }
  return first + std::log(sum + tail);
}

double cutoff_mean_log(double alpha, double rate, std::int64_t from) {
  // −∂ ln Z/∂α, central difference: the truncation error h²·(third cumulant)/6 is ~1e-10.
  const double h = 1e-5;
  return -(log_cutoff_norm(alpha + h, rate, from) - log_cutoff_norm(alpha - h, rate, from)) /
         (2 * h);
}

Result<CutoffFit> fit_power_law_cutoff(const ValueCounts& data, std::int64_t xmin,
                                       std::optional<double> fixed_alpha) {
  const auto it = std::lower_bound(data.values.begin(), data.values.end(), xmin);
  const auto first = static_cast<std::size_t>(it - data.values.begin());
  if (first + 1 >= data.values.size())
    return AnalysisError{fmt::format(
        "power law with cutoff: the tail from xmin = {} holds fewer than two distinct values",
        xmin)};
  const TailStatistics t = tail_statistics(data, first);
  auto best_rate = [&](double alpha) {
    return golden_minimum([&](double r) { return objective(t, alpha, r, xmin); }, 0.0, rate_high);
  };
  CutoffFit fit;
  fit.xmin = xmin;
  fit.n_tail = static_cast<std::int64_t>(t.n);
  fit.alpha = fixed_alpha
                  ? *fixed_alpha
                  : golden_minimum([&](double a) { return objective(t, a, best_rate(a), xmin); },
                                   alpha_low, alpha_high);
  fit.rate = best_rate(fit.alpha);
  fit.log_likelihood = -t.n * objective(t, fit.alpha, fit.rate, xmin);
  // The observed information by second differences of n·objective.
  const double ha = 1e-3, hr = std::max(1e-3 * fit.rate, 1e-7);
  auto f = [&](double a, double r) { return t.n * objective(t, a, r, xmin); };
  const double f0 = f(fit.alpha, fit.rate);
  const double faa =
      (f(fit.alpha + ha, fit.rate) - 2 * f0 + f(fit.alpha - ha, fit.rate)) / (ha * ha);
  if (fit.rate - hr <= 0) {
    fit.rate_error = NAN;  // at the boundary: no cutoff resolved
    fit.alpha_error = 1 / std::sqrt(faa);
    return fit;
  }
  const double frr =
      (f(fit.alpha, fit.rate + hr) - 2 * f0 + f(fit.alpha, fit.rate - hr)) / (hr * hr);
  if (fixed_alpha) {
    fit.alpha_error = 0;
    fit.rate_error = 1 / std::sqrt(frr);
    return fit;
  }
  const double far = (f(fit.alpha + ha, fit.rate + hr) - f(fit.alpha + ha, fit.rate - hr) -
                      f(fit.alpha - ha, fit.rate + hr) + f(fit.alpha - ha, fit.rate - hr)) /
                     (4 * ha * hr);
  const double det = faa * frr - far * far;
  fit.alpha_error = det > 0 ? std::sqrt(frr / det) : NAN;
  fit.rate_error = det > 0 ? std::sqrt(faa / det) : NAN;
  return fit;
}

std::int64_t sample_power_law_cutoff(gsl_rng* rng, double alpha, double rate, std::int64_t xmin) {
  const DiscretePowerLaw law(alpha, xmin);
  for (;;) {
    const std::int64_t s = law.sample(rng);
    if (uniform_open53(rng) < std::exp(-rate * static_cast<double>(s - xmin))) return s;
  }
}

}  // namespace sandpile::analysis
