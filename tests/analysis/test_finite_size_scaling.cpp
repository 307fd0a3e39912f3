// The moment analysis recovers τ and D from avalanches drawn from s^−τ·e^{−s/L^D} at four system
// sizes, within its bootstrap errors; the collapse coordinates are those of the scaling form.
#include "analysis/finite_size_scaling.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/power_law_cutoff.hpp"

namespace sandpile::analysis {
namespace {

std::vector<SizeSample> synthetic_sizes(double tau, double D, std::size_t per_size) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), 5);
  std::vector<SizeSample> out;
  for (double L : {50.0, 100.0, 200.0, 400.0}) {
    SizeSample s{L, std::vector<std::int64_t>(per_size)};
    const double rate = std::pow(L, -D);
    for (auto& v : s.values) v = sample_power_law_cutoff(rng.get(), tau, rate, 1);
    out.push_back(std::move(s));
  }
  return out;
}

TEST(FiniteSizeScaling, MomentAnalysisRecoversTauAndDWithinItsBootstrapErrors) {
  const double tau = 1.5, D = 1.2;
  const auto sizes = synthetic_sizes(tau, D, 20000);
  MomentScalingOptions options;
  options.replicates = 200;
  const auto m = moment_scaling(sizes, options);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_NEAR(m->D, D, 3 * m->D_error);
  EXPECT_NEAR(m->tau, tau, 3 * m->tau_error);
  // Errors small enough for the test to mean something.
  EXPECT_LT(m->D_error, 0.1);
  EXPECT_LT(m->tau_error, 0.15);
  // σ(q) = D(q + 1 − τ) at every q of the fit.
  ASSERT_EQ(m->sigma.size(), options.q.size());
  for (std::size_t k = 0; k < m->q.size(); ++k)
    EXPECT_NEAR(m->sigma[k], D * (m->q[k] + 1 - tau), 4 * m->sigma_error[k] + 0.02) << m->q[k];
  EXPECT_EQ(m->tau_replicates.size(), 200u);
}

TEST(FiniteSizeScaling, FewerThanThreeSizesDecideNothing) {
  auto sizes = synthetic_sizes(1.5, 1.2, 100);
  sizes.resize(2);
  EXPECT_FALSE(moment_scaling(sizes));
}

TEST(FiniteSizeScaling, CollapseCoordinatesAreTheScalingForm) {
  LogBin empty{}, bin{};
  bin.centre = 20, bin.count = 5, bin.density = 0.01, bin.density_error = 0.002;
  const auto c = collapse_points(std::vector<LogBin>{empty, bin}, 100, 1.5, 1.2);
  ASSERT_EQ(c.x.size(), 1u);  // the empty bin is left out
  EXPECT_DOUBLE_EQ(c.x[0], 20 / std::pow(100.0, 1.2));
  EXPECT_DOUBLE_EQ(c.y[0], std::pow(20.0, 1.5) * 0.01);
  EXPECT_DOUBLE_EQ(c.y_error[0], std::pow(20.0, 1.5) * 0.002);
}

TEST(FiniteSizeScaling, CollapsedHistogramsOfTwoSizesCoincide) {
  const double tau = 1.5, D = 1.2;
  const auto sizes = synthetic_sizes(tau, D, 20000);
  // At the x = s/L^D of each bin of the smallest size, the largest size's scaled density,
  // interpolated in log-log between its bins, agrees within three Poisson errors; a D wrong
  // by half a unit shifts the curves apart at the cutoff.
  auto worst_mismatch = [&](double d) {
    const auto a =
        collapse_points(log_binned_histogram(sizes[0].values), sizes[0].system_size, tau, d);
    const auto b =
        collapse_points(log_binned_histogram(sizes[3].values), sizes[3].system_size, tau, d);
    double worst = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i) {
      if (a.y_error[i] > 0.2 * a.y[i]) continue;  // too few avalanches in the bin
      for (std::size_t j = 0; j + 1 < b.x.size(); ++j)
        if (b.x[j] <= a.x[i] && a.x[i] < b.x[j + 1]) {
          const double f = std::log(a.x[i] / b.x[j]) / std::log(b.x[j + 1] / b.x[j]);
          const double y = std::exp((1 - f) * std::log(b.y[j]) + f * std::log(b.y[j + 1]));
          const double error = std::hypot(a.y_error[i], b.y_error[j], b.y_error[j + 1]);
          worst = std::max(worst, std::abs(a.y[i] - y) / error);
        }
    }
    return worst;
  };
  EXPECT_LT(worst_mismatch(D), 3.0);
  EXPECT_GT(worst_mismatch(D - 0.6), 3.0);
  EXPECT_GT(worst_mismatch(D + 0.6), 3.0);
}

}  // namespace
}  // namespace sandpile::analysis
