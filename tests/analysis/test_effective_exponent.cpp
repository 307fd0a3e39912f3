// The exponent a pure power-law fit gives on data with a cutoff: the pure law's own exponent
// without a cutoff, steeper the nearer the cutoff, and what the fit itself returns on a large
// sample drawn from the cutoff law.
#include "analysis/effective_exponent.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/power_law_cutoff.hpp"
#include "analysis/power_law_fit.hpp"

namespace sandpile::analysis {
namespace {

TEST(EffectiveExponent, WithoutACutoffItIsTheExponentItself) {
  EXPECT_NEAR(effective_exponent(1.7, 0.0, 1), 1.7, 1e-8);
  EXPECT_NEAR(effective_exponent(2.3, 0.0, 4), 2.3, 1e-8);
}

TEST(EffectiveExponent, ANearerCutoffSteepensTheFittedExponent) {
  const double far = effective_exponent(1.5, 1e-4, 2);
  const double mid = effective_exponent(1.5, 1e-2, 2);
  const double near = effective_exponent(1.5, 1e-1, 2);
  EXPECT_GT(far, 1.5);
  EXPECT_LT(far, mid);
  EXPECT_LT(mid, near);
}

TEST(EffectiveExponent, IsWhatThePowerLawFitReturnsOnALargeSample) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), 11);
  const double tau = 1.5, rate = 1.0 / 150;
  std::vector<std::int64_t> values(100000);
  for (auto& v : values) v = sample_power_law_cutoff(rng.get(), tau, rate, 1);
  const auto fit = fit_power_law(values, {.fixed_xmin = 3});
  ASSERT_TRUE(fit) << fit.error().message;
  const double expected = effective_exponent(tau, rate, 3);
  EXPECT_GT(expected, tau + 0.05);  // the cutoff matters at this size
  EXPECT_NEAR(fit->alpha, expected, 3 * fit->sigma);
}

}  // namespace
}  // namespace sandpile::analysis
