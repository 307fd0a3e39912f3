// Vuong tests: the published signs on words.txt, the right winner on samples of each law, and
// the statistic itself on a hand-made case.
#include "analysis/likelihood_ratio.hpp"

#include <cmath>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gtest/gtest.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"
#include "reference_data.hpp"

namespace sandpile::analysis {
namespace {

TEST(VuongTest, StatisticOfAHandMadeCase) {
  const std::vector<double> a{-1.0, -2.0, -1.5, -1.0}, b{-2.0, -2.0, -2.0, -2.0};
  // Differences 1, 0, 0.5, 1: R = 2.5, mean 0.625, population variance 0.171875.
  const VuongTest t = vuong_test(a, b);
  EXPECT_DOUBLE_EQ(t.log_ratio, 2.5);
  EXPECT_NEAR(t.normalized_ratio, 2.5 / (std::sqrt(0.171875) * 2.0), 1e-15);
  EXPECT_NEAR(t.p_value, std::erfc(2.5 / (std::sqrt(0.171875) * std::sqrt(8.0))), 1e-15);
  const VuongTest reversed = vuong_test(b, a);
  EXPECT_DOUBLE_EQ(reversed.normalized_ratio, -t.normalized_ratio);
  EXPECT_DOUBLE_EQ(reversed.p_value, t.p_value);
}

TEST(LikelihoodRatio, WordsHasThePublishedSigns) {
  // Published for words: vs log-normal 0.395 (p 0.69), vs exponential 9.09 (p 0.00).
  const auto data = testing::reference_data("words.txt");
  const auto fit = fit_power_law(data);
  ASSERT_TRUE(fit);
  const auto lr = compare_alternatives(data, *fit);
  EXPECT_GT(lr.versus_exponential.normalized_ratio, 0.0);
  EXPECT_NEAR(lr.versus_exponential.normalized_ratio, 9.09, 0.5);
  EXPECT_LT(lr.versus_exponential.p_value, 0.01);
  EXPECT_GT(lr.versus_lognormal.normalized_ratio, 0.0);
  EXPECT_GT(lr.versus_lognormal.p_value, 0.3);  // not significant, as published
  EXPECT_TRUE(lr.lognormal.converged);
}

TEST(LikelihoodRatio, ExponentialSampleFavoursTheExponential) {
  Rng rng = make_rng(12);
  std::vector<std::int64_t> data(3000);
  for (auto& x : data)
    x = 1 + static_cast<std::int64_t>(std::floor(gsl_ran_exponential(rng.get(), 15.0)));
  PowerLawFit fit;  // compare on the whole sample from xmin = 1
  fit.xmin = 1;
  fit.alpha = fit_power_law(data, {.fixed_xmin = 1})->alpha;
  const auto lr = compare_alternatives(data, fit);
  EXPECT_LT(lr.versus_exponential.normalized_ratio, -3.0);
  EXPECT_LT(lr.versus_exponential.p_value, 0.01);
  // 1 + floor(E), E exponential of mean 15, is geometric from 1 with rate exactly 1/15.
  EXPECT_NEAR(lr.exponential.rate, 1.0 / 15.0, 0.005);
}

TEST(LikelihoodRatio, PowerLawSampleBeatsTheExponential) {
  const DiscretePowerLaw law(2.2, 2);
  Rng rng = make_rng(13);
  std::vector<std::int64_t> data(10000);
  law.sample(rng.get(), data);
  const auto fit = fit_power_law(data, {.fixed_xmin = 2});
  ASSERT_TRUE(fit);
  const auto lr = compare_alternatives(data, *fit);
  EXPECT_GT(lr.versus_exponential.normalized_ratio, 0.0);
  EXPECT_LT(lr.versus_exponential.p_value, 0.01);
}

TEST(LikelihoodRatio, ExponentialFitHasTheClosedFormRate) {
  const std::vector<std::int64_t> tail{3, 4, 5, 3, 10};  // mean excess over 3: 2
  const auto fit = fit_discrete_exponential(tail, 3);
  EXPECT_NEAR(fit.rate, std::log(1.5), 1e-15);
  double ll = 0;
  for (auto x : tail) ll += std::log(1 - std::exp(-fit.rate)) - fit.rate * (x - 3);
  EXPECT_NEAR(fit.log_likelihood, ll, 1e-12);
  EXPECT_THROW(fit_discrete_exponential(std::vector<std::int64_t>{3, 3}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
