#include "analysis/two_sample.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gtest/gtest.h>

#include "analysis/replicates.hpp"

namespace sandpile::analysis {
namespace {

TEST(WelchDifference, EqualSpreadsGiveTheStudentTestOnPooledDegreesOfFreedom) {
  const std::vector<double> a{1, 2, 3}, b{2, 3, 4};
  const MeanDifference d = welch_difference(a, b);
  EXPECT_DOUBLE_EQ(d.difference, -1);
  EXPECT_NEAR(d.error, std::sqrt(2.0 / 3.0), 1e-14);
  EXPECT_NEAR(d.dof, 4, 1e-12);
  // t = 1.2247 on 4 degrees of freedom, two-sided (numerical integration of the t density).
  EXPECT_NEAR(d.p_value, 0.28786, 1e-4);
}

TEST(WelchDifference, AnAlmostExactSampleLeavesTheOtherSamplesDegreesOfFreedom) {
  const std::vector<double> scattered{1, 2, 3, 4, 5}, tight{10, 10.1, 9.9};
  const MeanDifference d = welch_difference(scattered, tight);
  EXPECT_NEAR(d.dof, 4.053, 1e-3);
  EXPECT_NEAR(d.error, std::sqrt(2.5 / 5 + 0.01 / 3), 1e-12);
  EXPECT_LT(d.p_value, 1e-3);
}

TEST(WelchDifference, ZeroSpreadIsDecidedByTheMeansAndOneValueIsRefused) {
  const std::vector<double> a{2, 2}, b{2, 2, 2}, c{3, 3};
  EXPECT_EQ(welch_difference(a, b).p_value, 1.0);
  EXPECT_EQ(welch_difference(a, c).p_value, 0.0);
  const std::vector<double> one{1};
  EXPECT_THROW((void)welch_difference(one, b), std::invalid_argument);
}

TEST(KolmogorovTail, MatchesTheTabulatedCriticalValues) {
  EXPECT_NEAR(kolmogorov_tail(1.358), 0.0500, 2e-4);
  EXPECT_NEAR(kolmogorov_tail(1.628), 0.0100, 1e-4);
  EXPECT_NEAR(kolmogorov_tail(1.0), 0.2700, 1e-4);
  EXPECT_EQ(kolmogorov_tail(0.1), 1.0);
  EXPECT_LT(kolmogorov_tail(3.0), 1e-7);
}

TEST(KsTwoSample, StatisticIsTheLargestGapBetweenTheStepFunctions) {
  const std::vector<std::int64_t> a{0, 0, 1, 2}, b{3, 1, 0, 1};
  EXPECT_DOUBLE_EQ(ks_two_sample(a, b).statistic, 0.25);
  EXPECT_DOUBLE_EQ(ks_two_sample(a, a).statistic, 0.0);
  EXPECT_EQ(ks_two_sample(a, a).p_value, 1.0);
  const std::vector<std::int64_t> low(50, 0), high(40, 5);
  EXPECT_DOUBLE_EQ(ks_two_sample(low, high).statistic, 1.0);
  EXPECT_LT(ks_two_sample(low, high).p_value, 1e-12);
}

std::vector<std::int64_t> geometric(double p, std::size_t n, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  std::vector<std::int64_t> v(n);
  for (auto& x : v) x = gsl_ran_geometric(rng.get(), p) - 1;
  return v;
}

TEST(KsTwoSample, TellsADifferentMeanSizeFromAnotherDrawOfTheSame) {
  const auto a = geometric(0.4, 600, 1), same = geometric(0.4, 900, 2),
             larger = geometric(0.3, 900, 3);
  EXPECT_GT(ks_two_sample(a, same).p_value, 0.05);
  EXPECT_LT(ks_two_sample(a, larger).p_value, 0.01);
}

TEST(RateRatio, IsTheExactConditionalBinomialTest) {
  EXPECT_NEAR(rate_ratio_p_value(0, 100, 10, 100), 2 * std::pow(0.5, 10), 1e-15);
  // 9 large avalanches in 1500 drops against 19 in 900: twice P(X <= 9), X ~ Bin(28, 0.625).
  EXPECT_NEAR(rate_ratio_p_value(9, 1500, 19, 900), 0.0021814, 1e-6);
  EXPECT_DOUBLE_EQ(rate_ratio_p_value(9, 1500, 19, 900), rate_ratio_p_value(19, 900, 9, 1500));
  EXPECT_EQ(rate_ratio_p_value(7, 300, 7, 300), 1.0);
  EXPECT_EQ(rate_ratio_p_value(0, 300, 0, 900), 1.0);
}

}  // namespace
}  // namespace sandpile::analysis
