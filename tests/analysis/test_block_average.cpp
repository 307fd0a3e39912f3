// Blocking and the autocorrelation time on AR(1) series, whose error of the mean is known:
// σ_mean = σ/√n·√((1 + φ)/(1 − φ)) with σ² = σ_ε²/(1 − φ²) the stationary variance.
#include "analysis/block_average.hpp"

#include <cmath>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

std::vector<double> ar1(double phi, std::size_t n, unsigned long seed) {
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  std::vector<double> x(n);
  double v = gsl_ran_gaussian(rng, 1.0 / std::sqrt(1 - phi * phi));  // start stationary
  for (auto& xi : x) {
    xi = v;
    v = phi * v + gsl_ran_gaussian(rng, 1.0);
  }
  gsl_rng_free(rng);
  return x;
}

double analytic_sem(double phi, std::size_t n) {
  const double sigma = 1.0 / std::sqrt(1 - phi * phi);
  return sigma / std::sqrt(static_cast<double>(n)) * std::sqrt((1 + phi) / (1 - phi));
}

TEST(BlockAverage, MatchesAnalyticErrorOfAnAr1SeriesWithinTenPercent) {
  const double phi = 0.8;
  const std::size_t n = std::size_t{1} << 16;
  for (unsigned long seed : {1ul, 2ul, 3ul}) {
    const auto x = ar1(phi, n, seed);
    const BlockAverage b = block_average(x);
    EXPECT_TRUE(b.plateau_found);
    EXPECT_EQ(b.samples_used, n);
    EXPECT_NEAR(b.sem / analytic_sem(phi, n), 1.0, 0.10) << "seed " << seed;
    // The naive error ignores the correlation and is three times too small here.
    EXPECT_LT(b.levels[0].sem, 0.5 * b.sem);
  }
}

TEST(BlockAverage, UncorrelatedSeriesNeedsNoBlocking) {
  const auto x = ar1(0.0, 1 << 14, 7);
  const BlockAverage b = block_average(x);
  EXPECT_TRUE(b.plateau_found);
  EXPECT_EQ(b.chosen_level, 0u);
  EXPECT_NEAR(b.sem / analytic_sem(0.0, 1 << 14), 1.0, 0.05);
}

TEST(BlockAverage, UsesTheLatestPowerOfTwoSamples) {
  std::vector<double> x(100, 1.0);
  for (std::size_t i = 0; i < 36; ++i) x[i] = 1e6;  // a transient at the start is dropped
  for (std::size_t i = 36; i < 100; ++i) x[i] = (i % 2) ? 1.0 : -1.0;
  const BlockAverage b = block_average(x);
  EXPECT_EQ(b.samples_used, 64u);
  EXPECT_NEAR(b.mean, 0.0, 1e-15);
}

TEST(BlockAverage, RejectsShortSeries) {
  EXPECT_THROW(block_average(std::vector<double>(31, 0.0)), std::invalid_argument);
}

TEST(AutocorrelationTime, MatchesAr1TimeAndError) {
  const double phi = 0.8;
  const std::size_t n = std::size_t{1} << 16;
  const auto x = ar1(phi, n, 11);
  const auto t = integrated_autocorrelation(x);
  EXPECT_TRUE(t.window_found);
  const double tau = 0.5 * (1 + phi) / (1 - phi);  // 4.5
  EXPECT_NEAR(t.tau_int / tau, 1.0, 0.10);
  EXPECT_NEAR(t.effective_samples, static_cast<double>(n) / (2 * t.tau_int), 1e-9);
  EXPECT_NEAR(t.sem / analytic_sem(phi, n), 1.0, 0.10);
}

TEST(AutocorrelationTime, ConstantSeriesHasNoError) {
  const auto t = integrated_autocorrelation(std::vector<double>(64, 3.0));
  EXPECT_EQ(t.sem, 0.0);
  EXPECT_EQ(t.mean, 3.0);
}

}  // namespace
}  // namespace sandpile::analysis
