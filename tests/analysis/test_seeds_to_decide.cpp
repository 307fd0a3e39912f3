// Seeds to decide at 80 % power: the textbook cases and the monotonicity a reader relies on.
#include "analysis/seeds_to_decide.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

TEST(SeedsToDecide, AnEffectOfOneSpreadNeedsTenPairs) {
  // Two-sided 5 %, 80 % power, δ/sd = 1: n = 10 (√10 = 3.162 ≥ t_0.975(9) + t_0.8(9) = 3.145,
  // while √9 = 3 < t_0.975(8) + t_0.8(8) = 3.195). The normal approximation would say 8.
  EXPECT_EQ(pairs_to_decide(1.0, 1.0), 10u);
  EXPECT_EQ(pairs_to_decide(2.0, 2.0), 10u);  // only the ratio matters
  EXPECT_LT(*pairs_to_decide(2.0, 1.0), 10u);
  EXPECT_GT(*pairs_to_decide(0.5, 1.0), 30u);
}

TEST(SeedsToDecide, NoDistanceOrTooCloseHasNoAnswer) {
  EXPECT_FALSE(pairs_to_decide(0.0, 1.0));
  EXPECT_FALSE(pairs_to_decide(-1.0, 1.0));
  EXPECT_FALSE(pairs_to_decide(1e-3, 1.0));  // beyond max_seeds
  EXPECT_FALSE(pairs_to_decide(1.0, std::nan("")));
}

TEST(SeedsToDecide, TwoIndependentEnsemblesNeedMoreThanPairs) {
  const auto pairs = pairs_to_decide(1.0, std::sqrt(2.0));
  const auto each = seeds_each_to_decide(1.0, 1.0, 1.0);
  ASSERT_TRUE(pairs && each);
  // The same spread of a difference, but on 2(n − 1) degrees of freedom: no more seeds a side.
  EXPECT_LE(*each, *pairs);
  EXPECT_GE(*each + 1, *pairs);
}

TEST(SeedsToDecide, LackOfFitPowerIsTheLevelWithoutLackAndGrowsWithIt) {
  EXPECT_NEAR(lack_of_fit_power(0, 4, 24, 0.01), 0.01, 1e-12);
  EXPECT_LT(lack_of_fit_power(5, 4, 24, 0.01), lack_of_fit_power(20, 4, 24, 0.01));
  // F = 3.93 on (4, 24) at five seeds a shape (p = 0.014): more seeds reject it.
  const auto k = seeds_to_reject_line(3.93, 6, 5, 0.01);
  ASSERT_TRUE(k);
  EXPECT_GT(*k, 5u);
  EXPECT_LT(*k, 20u);
  EXPECT_FALSE(seeds_to_reject_line(0.8, 6, 5, 0.01));  // no lack of fit to find
}

}  // namespace
}  // namespace sandpile::analysis
