// The slope lines drawn over every picture: the Eq. 11–13 triangle of each half-pile, whose slope
// is the Φ the records store.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/measure/slope_lines.hpp"

namespace sandpile {
namespace {

constexpr double radians_per_degree = M_PI / 180;

TEST(SlopeLines, EachHalfIsTheEq13TriangleFromTheApexOnTheAxisToTheToe) {
  SurfaceProfile profile;
  profile.axis_x_m = 0;
  profile.base_y_m = 1e-3;
  PileSlope slope;
  slope.left = {30, 25, 0.05, 0.012, 0.011};  // eq13, fit, extent, H, fit intercept
  slope.right = {20, 22, 0.04, 0.010, 0.009};
  PileSnapshot s;
  add_slope_lines(s, profile, slope);
  ASSERT_EQ(s.slope_lines.size(), 2u);
  const SlopeLine& left = s.slope_lines[0];
  const SlopeLine& right = s.slope_lines[1];
  EXPECT_DOUBLE_EQ(left.x_from_m, 0);
  EXPECT_DOUBLE_EQ(left.y_from_m, 1e-3 + 0.012);
  EXPECT_DOUBLE_EQ(left.y_to_m, 1e-3);
  EXPECT_NEAR(left.x_to_m, -0.012 / std::tan(30 * radians_per_degree), 1e-15);
  EXPECT_DOUBLE_EQ(right.y_from_m, 1e-3 + 0.010);
  EXPECT_NEAR(right.x_to_m, 0.010 / std::tan(20 * radians_per_degree), 1e-15);
  // Drawn, each line rises at the stored Φ, not at the flank fit's angle.
  for (const auto& [line, phi] : {std::pair{left, 30.0}, std::pair{right, 20.0}})
    EXPECT_NEAR(std::atan((line.y_from_m - line.y_to_m) / std::abs(line.x_to_m - line.x_from_m)),
                phi * radians_per_degree, 1e-12);
}

TEST(SlopeLines, AHalfWithoutHeightOrSlopeHasNoLine) {
  SurfaceProfile profile;
  PileSlope slope;
  slope.right = {20, 22, 0.04, 0.010, 0.009};
  PileSnapshot s;
  add_slope_lines(s, profile, slope);  // the left half is empty
  ASSERT_EQ(s.slope_lines.size(), 1u);
  EXPECT_GT(s.slope_lines[0].x_to_m, 0);
  slope.right.eq13_deg = std::nan("");
  PileSnapshot none;
  add_slope_lines(none, profile, slope);
  EXPECT_TRUE(none.slope_lines.empty());
}

}  // namespace
}  // namespace sandpile
