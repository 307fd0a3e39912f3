// The power law with an exponential cutoff: its normalisation against a brute-force sum, and its
// fit recovering a known exponent and cutoff from a sample drawn from it.
#include "analysis/power_law_cutoff.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/hurwitz_zeta.hpp"

namespace sandpile::analysis {
namespace {

std::vector<std::int64_t> draw(double alpha, double rate, std::int64_t xmin, std::size_t n,
                               unsigned long seed) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  std::vector<std::int64_t> out(n);
  for (auto& v : out) v = sample_power_law_cutoff(rng.get(), alpha, rate, xmin);
  return out;
}

TEST(PowerLawCutoff, NormalisationMatchesTheBruteForceSum) {
  for (double alpha : {0.7, 1.5, 2.5})
    for (double rate : {0.5, 0.01, 1e-3}) {
      double sum = 0;
      for (std::int64_t s = 3; s < 200'000; ++s)
        sum += std::exp(-alpha * std::log(static_cast<double>(s)) - rate * static_cast<double>(s));
      EXPECT_NEAR(log_cutoff_norm(alpha, rate, 3), std::log(sum), 1e-9)
          << "alpha " << alpha << " rate " << rate;
    }
  // Without a cutoff it is the Hurwitz zeta of the pure power law.
  EXPECT_NEAR(log_cutoff_norm(1.8, 0.0, 2), log_hurwitz_zeta(1.8, 2.0), 1e-9);
  EXPECT_TRUE(std::isinf(log_cutoff_norm(0.9, 0.0, 1)));
}

TEST(PowerLawCutoff, FitRecoversExponentAndCutoffWithinItsErrors) {
  const double alpha = 1.5, cutoff = 200.0;
  const auto data = count_values(draw(alpha, 1 / cutoff, 1, 40000, 7));
  ASSERT_TRUE(data);
  const auto fit = fit_power_law_cutoff(*data, 1);
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_NEAR(fit->alpha, alpha, 3 * fit->alpha_error);
  EXPECT_NEAR(fit->rate, 1 / cutoff, 3 * fit->rate_error);
  EXPECT_LT(fit->alpha_error, 0.02);
  EXPECT_LT(fit->rate_error, 0.3 / cutoff);
  // With the exponent fixed at the truth only the rate is fitted, and it is no worse.
  const auto fixed = fit_power_law_cutoff(*data, 1, alpha);
  ASSERT_TRUE(fixed);
  EXPECT_EQ(fixed->alpha, alpha);
  EXPECT_NEAR(fixed->rate, 1 / cutoff, 3 * fixed->rate_error);
}

TEST(PowerLawCutoff, APurePowerLawFitsNoCutoff) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), 3);
  // Rate 0 is the pure power law: the fitted cutoff lies far beyond the largest value.
  const auto values = draw(2.2, 0.0, 1, 20000, 3);
  const auto data = count_values(values);
  ASSERT_TRUE(data);
  const auto fit = fit_power_law_cutoff(*data, 1);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->alpha, 2.2, 0.05);
  EXPECT_LT(fit->rate, 1.0 / static_cast<double>(data->values.back()));
}

TEST(PowerLawCutoff, TooShortATailIsAnError) {
  const auto data = count_values(std::vector<std::int64_t>{1, 2, 2, 5});
  ASSERT_TRUE(data);
  EXPECT_FALSE(fit_power_law_cutoff(*data, 5));
}

}  // namespace
}  // namespace sandpile::analysis
