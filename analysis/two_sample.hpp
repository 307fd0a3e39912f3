// Two-sample tests for "does this setting change the pile?": the same observable from two
// ensembles of piles (say with and without sleeping) compared with the error the seeds give.
// Piles are the independent units; drops within one pile are correlated, so the tests that pool
// drops (KS, tail counts) are read beside the per-seed ones, never instead of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace sandpile::analysis {

// Welch's unequal-variance comparison of two means, one value per pile.
struct MeanDifference {
  double difference;  // mean(a) − mean(b)
  double error;       // √(s_a²/n_a + s_b²/n_b)
  double dof;         // Welch–Satterthwaite degrees of freedom
  double p_value;     // two-sided, Student t on dof
};

// Needs at least two values in each sample; with zero variance in both, error is 0 and p is 1
// for equal means, 0 otherwise.
MeanDifference welch_difference(std::span<const double> a, std::span<const double> b);

// Two-sample Kolmogorov–Smirnov test over integer data such as avalanche sizes.
struct KsTest {
  double statistic;  // D = max |F_a − F_b| over the pooled values
  double p_value;    // asymptotic, with Stephens' small-sample correction; ties (most sizes
                     // are 0 or 1) make it conservative
};

KsTest ks_two_sample(std::span<const std::int64_t> a, std::span<const std::int64_t> b);

// Kolmogorov's Q_KS(λ) = 2 Σ_{k≥1} (−1)^{k−1} exp(−2k²λ²), the tail of the KS distribution.
double kolmogorov_tail(double lambda);

// Two event counts from two exposures (k_a events in n_a drops against k_b in n_b): given their
// sum, k_a is binomial with p = n_a/(n_a + n_b) if the rates are equal. Exact, two-sided
// (twice the smaller tail, at most 1).
double rate_ratio_p_value(std::size_t k_a, std::size_t n_a, std::size_t k_b, std::size_t n_b);

}  // namespace sandpile::analysis
