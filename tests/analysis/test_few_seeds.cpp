// Student-t statistics of a few piles, against hand-computed values.
#include "analysis/few_seeds.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

TEST(FewSeeds, TQuantilesAreStudentsNotTheNormals) {
  EXPECT_NEAR(t_quantile95(4), 2.776445, 1e-6);  // tables: t_0.975(4) = 2.7764
  EXPECT_NEAR(t_quantile95(1e6), 1.959964, 1e-5);
  EXPECT_NEAR(t_quantile(0.8, 9), 0.8834, 1e-4);  // tables: t_0.8(9) = 0.883
  EXPECT_TRUE(std::isnan(t_quantile95(0)));
  // A standard error of five seeds enters the 2σ rule 1.42 times wider.
  EXPECT_NEAR(t_scaled_sigma(1.0, 4), 2.776445 / 1.959964, 1e-6);
}

TEST(FewSeeds, PairedDifferenceByHand) {
  // Differences 3, 3.5, 3, 4, 1.5: mean 3, Σ(d − 3)² = 3.5, sd = √(3.5/4), se = sd/√5.
  const std::vector<double> a{26, 27, 25, 28, 24}, b{23, 23.5, 22, 24, 22.5};
  const PairedDifference d = paired_difference(a, b);
  EXPECT_EQ(d.pairs, 5u);
  EXPECT_NEAR(d.mean, 3.0, 1e-12);
  EXPECT_NEAR(d.sd, std::sqrt(3.5 / 4), 1e-12);
  EXPECT_NEAR(d.error, 0.418330, 1e-6);
  EXPECT_DOUBLE_EQ(d.dof, 4);
  EXPECT_NEAR(d.ci95.low, 3 - 2.776445 * 0.418330, 1e-5);
  EXPECT_NEAR(d.ci95.high, 3 + 2.776445 * 0.418330, 1e-5);
}

TEST(FewSeeds, PairingRemovesTheSpreadTheTwoValuesOfAPileShare) {
  // The piles differ a lot from each other but each pile moves by about 1 between the sizes:
  // unpaired, the spread of the piles would hide it.
  const std::vector<double> a{20, 25, 30, 35, 40}, b{19.1, 24, 28.9, 34.1, 39};
  const PairedDifference d = paired_difference(a, b);
  EXPECT_GT(d.ci95.low, 0.8);
  EXPECT_LT(d.ci95.high, 1.2);
  const Sample unpaired = sample_of(a);
  EXPECT_GT(unpaired.error, 10 * d.error);
}

TEST(FewSeeds, PredictionIntervalOfOneMorePile) {
  // 1 … 5: mean 3, sd² = 2.5, so sd·√(1 + 1/5) = √3; t_0.975(4) = 2.776445.
  const std::vector<double> v{1, 2, 3, 4, 5};
  const Sample s = sample_of(v);
  EXPECT_NEAR(s.mean, 3, 1e-12);
  EXPECT_NEAR(s.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.prediction95.high - 3, 2.776445 * std::sqrt(3.0), 1e-5);
  EXPECT_NEAR(s.ci95.high - 3, 2.776445 * std::sqrt(2.5 / 5), 1e-5);
  EXPECT_GT(s.prediction95.high - s.mean, 2 * (s.ci95.high - s.mean));
}

TEST(FewSeeds, TooFewOrUnequalSamplesAreRefused) {
  const std::vector<double> one{1}, two{1, 2}, three{1, 2, 3};
  EXPECT_THROW((void)paired_difference(one, one), std::invalid_argument);
  EXPECT_THROW((void)paired_difference(two, three), std::invalid_argument);
  EXPECT_THROW((void)sample_of(one), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
