// The lack-of-fit F test against a case computed by hand.
#include "analysis/lack_of_fit.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

TEST(LackOfFit, ByHand) {
  // x = 0, 1, 2 with values {0, 2}, {3, 5}, {2, 4}: means 1, 4, 3. OLS over the six values:
  // slope 1, intercept 5/3. Lack SS = 2·((1 − 5/3)² + (4 − 8/3)² + (3 − 11/3)²) = 16/3 on 1 dof;
  // pure SS = 6 on 3 dof; F = (16/3)/2 = 8/3. F(1, 3) = t(3)², t = 1.63299: p = 0.20097 from
  // the closed-form t(3) distribution.
  const std::vector<Group> groups{{0, {0, 2}}, {1, {3, 5}}, {2, {2, 4}}};
  const LackOfFit f = lack_of_fit(groups);
  EXPECT_NEAR(f.line.slope, 1, 1e-12);
  EXPECT_NEAR(f.line.intercept, 5.0 / 3, 1e-12);
  EXPECT_NEAR(f.lack_ss, 16.0 / 3, 1e-12);
  EXPECT_NEAR(f.pure_ss, 6, 1e-12);
  EXPECT_DOUBLE_EQ(f.df_lack, 1);
  EXPECT_DOUBLE_EQ(f.df_pure, 3);
  EXPECT_NEAR(f.pooled_sd, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.f_statistic, 8.0 / 3, 1e-12);
  EXPECT_NEAR(f.p_value, 0.20097, 1e-4);
}

TEST(LackOfFit, PointsOnALineAreNotRejectedAndABendIs) {
  const std::vector<Group> line{{0, {0.9, 1.1}}, {1, {1.9, 2.1}}, {2, {2.9, 3.1}}, {3, {3.9, 4.1}}};
  EXPECT_GT(lack_of_fit(line).p_value, 0.5);
  // Rising, then level: far off a line at this seed spread.
  const std::vector<Group> bend{{0, {0.9, 1.1}}, {1, {2.9, 3.1}}, {2, {2.9, 3.1}}, {3, {2.9, 3.1}}};
  EXPECT_LT(lack_of_fit(bend).p_value, 0.01);
}

TEST(LackOfFit, NeedsThreeGroupsAndReplicates) {
  const std::vector<Group> two{{0, {1, 2}}, {1, {2, 3}}};
  EXPECT_THROW((void)lack_of_fit(two), std::invalid_argument);
  const std::vector<Group> single{{0, {1}}, {1, {2}}, {2, {4}}};
  EXPECT_THROW((void)lack_of_fit(single), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
