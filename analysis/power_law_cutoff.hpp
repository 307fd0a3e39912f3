// The discrete power law with an exponential cutoff, P(s) ∝ s^−α·e^{−s/s_c} for integers
// s >= xmin (CSN section 5, "power law with cutoff"): the form a finite system gives its
// avalanches, whose largest sizes are limited by the system (the finite platform, issue #34).
// Its maximum-likelihood fit beside the pure power law says how much the cutoff moves the
// exponent; its sampler gives the tests data with a known exponent and cutoff.
#pragma once

#include <cstdint>
#include <optional>

#include <gsl/gsl_rng.h>

#include "analysis/power_law_fit.hpp"
#include "analysis/result.hpp"

namespace sandpile::analysis {

// ln Σ_{s >= xmin} s^−α e^{−λ s}; λ = 0 is the pure power law (α > 1 then). Summed exactly over
// the first terms, the rest by the integral from the midpoint (an error far below 1e-10).
double log_cutoff_norm(double alpha, double rate, std::int64_t xmin);

struct CutoffFit {
  double alpha = 0;  // exponent
  double rate = 0;   // λ = 1/s_c, per grain; 0: no cutoff found within the data
  double alpha_error = 0, rate_error = 0;  // from the observed information (numerical Hessian)
  std::int64_t xmin = 0;
  std::int64_t n_tail = 0;
  double log_likelihood = 0;
  double cutoff() const { return rate > 0 ? 1.0 / rate : INFINITY; }
};

// The maximum-likelihood (α, λ) over the values >= xmin, or λ alone with α fixed. Error when the
// tail holds fewer than two distinct values.
Result<CutoffFit> fit_power_law_cutoff(const ValueCounts& data, std::int64_t xmin,
                                       std::optional<double> fixed_alpha = std::nullopt);

// Mean of ln s under the law over s >= from: what the pure power law's maximum likelihood
// matches (effective_exponent.hpp).
double cutoff_mean_log(double alpha, double rate, std::int64_t from);

// An exact draw: a discrete power law from xmin accepted with probability e^{−λ(s − xmin)}.
std::int64_t sample_power_law_cutoff(gsl_rng* rng, double alpha, double rate, std::int64_t xmin);

}  // namespace sandpile::analysis
