// The discrete log-normal: normalised, fitted back from its own samples, and carried to its
// power-law limit (a = 0) instead of drifting off when the data are a power law.
#include "analysis/discrete_lognormal.hpp"

#include <cmath>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gtest/gtest.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"

namespace sandpile::analysis {
namespace {

TEST(DiscreteLognormal, PointMassesSumToOne) {
  for (auto [mu, sigma, xmin] :
       {std::tuple{1.0, 0.8, std::int64_t{1}}, std::tuple{2.5, 1.5, std::int64_t{4}},
        std::tuple{0.0, 0.2, std::int64_t{1}}}) {
    DiscreteLognormalFit law;
    law.quadratic = 1 / (2 * sigma * sigma), law.linear = mu / (sigma * sigma), law.xmin = xmin;
    double sum = 0;
    for (std::int64_t x = xmin; x < 200000; ++x) sum += std::exp(law.log_pmf(x));
    EXPECT_NEAR(sum, 1.0, 1e-9) << mu << " " << sigma;
    EXPECT_NEAR(law.mu(), mu, 1e-12);
    EXPECT_NEAR(law.sigma(), sigma, 1e-12);
  }
}

TEST(DiscreteLognormal, PointMassMatchesTheNormalCdfDifference) {
  DiscreteLognormalFit law;
  const double mu = 1.2, sigma = 0.7;
  law.quadratic = 1 / (2 * sigma * sigma), law.linear = mu / (sigma * sigma), law.xmin = 2;
  auto cdf = [&](double y) {
    return 0.5 * std::erfc(-(std::log(y) - mu) / (sigma * std::sqrt(2.0)));
  };
  for (std::int64_t x : {2, 3, 7, 20}) {
    const double expected = (cdf(x + 0.5) - cdf(x - 0.5)) / (1 - cdf(1.5));
    EXPECT_NEAR(std::exp(law.log_pmf(x)), expected, 1e-13) << x;
  }
}

TEST(DiscreteLognormal, FitRecoversTheParametersOfItsOwnSamples) {
  Rng rng = make_rng(31);
  const double mu = 2.0, sigma = 0.9;
  std::vector<std::int64_t> tail;
  while (tail.size() < 5000) {
    const auto x = static_cast<std::int64_t>(std::llround(gsl_ran_lognormal(rng.get(), mu, sigma)));
    if (x >= 3) tail.push_back(x);  // truncated at xmin = 3
  }
  const auto fit = fit_discrete_lognormal(tail, 3);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.mu(), mu, 0.1);
  EXPECT_NEAR(fit.sigma(), sigma, 0.05);
}

TEST(DiscreteLognormal, PowerLawDataDriveItToThePowerLawLimit) {
  const DiscretePowerLaw law(2.1, 5);
  Rng rng = make_rng(32);
  std::vector<std::int64_t> tail(4000);
  law.sample(rng.get(), tail);
  const auto fit = fit_discrete_lognormal(tail, 5);
  EXPECT_TRUE(fit.converged);
  // Near the limit ln P ≈ (b − 1)·ln x − a·(ln x)²: a small, 1 − b near the exponent.
  EXPECT_LT(fit.quadratic, 5e-3);
  EXPECT_NEAR(1 - fit.linear, 2.1, 0.2);
  EXPECT_GT(fit.sigma(), 10.0);
}

}  // namespace
}  // namespace sandpile::analysis
