// Grain sizes follow the asked Gaussian, clipped at ±3σ; the platform is a touching row.
#include <gtest/gtest.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <cmath>

#include "engine/protocol/drop_placement.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

TEST(Sizes, GaussianHasTheAskedMeanAndSpread) {
  for (double spread : {0.0, 0.1, 0.25}) {
    auto c = test::composite_scene(effect_gravity | effect_platform);
    c.grain.relative_spread = spread;
    DropPlacement drop(c);
    const int n = 40000;
    double s = 0, s2 = 0, lo = 1, hi = 0;
    for (int k = 0; k < n; ++k) {
      const double x = drop.draw_size();
      s += x;
      s2 += x * x;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const double mean = s / n, sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
    const double sigma = spread * 3e-3;
    // Clipping at ±3σ narrows the law: sd = σ sqrt(1 − 2·3 φ(3)/(2Φ(3) − 1)).
    const double clipped =
        sigma * std::sqrt(1 - 6 * gsl_ran_gaussian_pdf(3, 1) / (2 * gsl_cdf_ugaussian_P(3) - 1));
    EXPECT_NEAR(mean, 3e-3, 4 * sigma / std::sqrt(n) + 1e-15) << spread;
    EXPECT_NEAR(sd, clipped, 0.03 * clipped + 1e-15) << spread;
    EXPECT_GE(lo, 3e-3 - 3 * sigma - 1e-15);
    EXPECT_LE(hi, 3e-3 + 3 * sigma + 1e-15);
  }
}

TEST(Sizes, WideSpreadIsTruncatedToPositiveSizes) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.grain.relative_spread = 0.4;
  DropPlacement drop(c);
  for (int k = 0; k < 20000; ++k) ASSERT_GT(drop.draw_size(), 0.0);
}

TEST(Platform, DisksTouchTheirNeighboursAndCoverTheFiniteLength) {
  PlatformParams p;
  p.finite = true;
  p.length_m = 0.1;
  Platform plat(p, 0.0, Rng(3, RngStream::platform));
  for (std::size_t k = 1; k < plat.size(); ++k)
    EXPECT_NEAR(plat.x()[k] - plat.x()[k - 1], plat.radius()[k] + plat.radius()[k - 1], 1e-15);
  EXPECT_GE(plat.left_edge(), -0.05);
  EXPECT_LE(plat.right_edge(), 0.05);
  EXPECT_GT(plat.right_edge() - plat.left_edge(), 0.1 - 4 * 3.9e-3);
}

TEST(Platform, InfinitePlatformGrowsToCoverThePile) {
  PlatformParams p;
  Platform plat(p, 0.0, Rng(3, RngStream::platform));
  EXPECT_TRUE(plat.cover(-0.5, 0.7));
  EXPECT_LT(plat.left_edge(), -0.5);
  EXPECT_GT(plat.right_edge(), 0.7);
  EXPECT_FALSE(plat.cover(-0.5, 0.7));
}

}  // namespace
}  // namespace sandpile
