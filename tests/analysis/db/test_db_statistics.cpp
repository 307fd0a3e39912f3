// The statistics behind the database analyses, on plain vectors: the slope trend and its
// interval, the seed error, the weighted Φ-against-S fit and the count of missed avalanches.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/db/mass_series.hpp"
#include "analysis/db/shape_fit.hpp"
#include "analysis/db/slope_statistics.hpp"

namespace sandpile::analysis::db {
namespace {

// Φ_n = base + trend·n + AR(1) noise of correlation phi: the slope after a drop remembers the
// slope before it.
std::vector<double> slope_series(int n, double base, double trend, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.3);
  std::vector<double> y;
  double e = 0;
  for (int i = 1; i <= n; ++i) {
    e = phi * e + noise(rng);
    y.push_back(base + trend * i + e);
  }
  return y;
}

std::vector<double> drops(int n) {
  std::vector<double> x;
  for (int i = 1; i <= n; ++i) x.push_back(i);
  return x;
}

TEST(SlopeStatistics, FlatCorrelatedSeriesHasATrendConsistentWithZero) {
  const auto y = slope_series(512, 21, 0, 0.9, 11);
  const SeriesSlope s = analyse_slope_series(drops(512), y, 0.5);
  EXPECT_EQ(s.first_used, 256u);
  EXPECT_EQ(s.used, 256u);
  EXPECT_TRUE(s.trend.consistent_with_zero()) << s.trend.ci95.low << " " << s.trend.ci95.high;
  // The correction for correlation widens the interval well beyond the naive one.
  EXPECT_GT(s.trend.dof, 5);
  EXPECT_LT(s.trend.dof, 256 / 4);
  EXPECT_NEAR(s.mean, 21, 4 * s.sem);
}

TEST(SlopeStatistics, TrendingSeriesHasATrendExcludingZero) {
  const auto y = slope_series(512, 21, 0.01, 0.9, 11);
  const SeriesSlope s = analyse_slope_series(drops(512), y, 0.5);
  EXPECT_FALSE(s.trend.consistent_with_zero());
  EXPECT_GT(s.trend.ci95.low, 0);
  EXPECT_NEAR(s.trend.slope, 0.01, 3 * s.trend.error);
}

TEST(SlopeStatistics, TransientIsLeftOutOfTheMean) {
  std::vector<double> y(100, 30.0);
  for (int i = 50; i < 100; ++i) y[i] = 20.0 + (i % 2 == 0 ? 0.1 : -0.1);
  const SeriesSlope s = analyse_slope_series(drops(100), y, 0.5);
  EXPECT_DOUBLE_EQ(s.mean, 20.0);
  const SeriesSlope all = analyse_slope_series(drops(100), y, 0.0);
  EXPECT_DOUBLE_EQ(all.mean, 25.0);
}

TEST(SlopeStatistics, SeedErrorIsTheStandardErrorOfTheRunMeans) {
  std::vector<SeriesSlope> runs(3);
  runs[0].mean = 20.0, runs[1].mean = 21.0, runs[2].mean = 23.0;
  for (auto& r : runs) r.sem = 0.2, r.trend = {0.001, 0.0005, {0, 0.002}, 10};
  runs[2].trend.slope = 0.004;
  const EnsembleSlope e = combine_seeds(runs);
  const double mean = 64.0 / 3,
               sd = std::sqrt(((20 - mean) * (20 - mean) + (21 - mean) * (21 - mean) +
                               (23 - mean) * (23 - mean)) /
                              2);
  EXPECT_DOUBLE_EQ(e.mean, mean);
  EXPECT_NEAR(e.seed_sem, sd / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.within_sem, std::sqrt(3 * 0.04) / 3, 1e-12);
  EXPECT_NEAR(e.trend.slope, 0.002, 1e-15);
  // t(0.975, 2 dof) = 4.3027 times sd(0.001, 0.001, 0.004)/√3.
  EXPECT_NEAR(e.trend.ci95.high - e.trend.slope,
              4.302652729911275 * std::sqrt(3e-6) / std::sqrt(3.0), 1e-9);
}

TEST(ShapeFit, RecoversTheLawOnBothBranchesAndCombined) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.2);
  std::vector<ShapePoint> points;
  for (double a : {2.2, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 25.0, 40.0}) {
    const double s = shape_value(a);
    points.push_back({a, s, 130 * s + 5 + noise(rng), 0.2, shape_branch(a)});
  }
  const ShapeFits fits = fit_slope_against_shape(points);
  ASSERT_TRUE(fits.combined.fit && fits.lower.fit && fits.upper.fit);
  EXPECT_EQ(fits.lower.points, 5u);
  EXPECT_EQ(fits.upper.points, 4u);
  EXPECT_EQ(fits.combined.points, 9u);
  EXPECT_TRUE(fits.combined.paper_in_ci95);
  EXPECT_LT(fits.combined.fit->slope_ci95.low, 130);
  EXPECT_GT(fits.combined.fit->slope_ci95.high, 130);
  EXPECT_NEAR(fits.combined.fit->intercept, 5, 3 * fits.combined.fit->intercept_error);
  // A different law is told apart: 100·S is many standard errors from 130.
  for (auto& p : points) p.slope_deg = 100 * p.shape + 5;
  const ShapeFits other = fit_slope_against_shape(points);
  EXPECT_FALSE(other.combined.paper_in_ci95);
}

TEST(ShapeFit, TooFewPointsGiveNoLine) {
  const std::vector<ShapePoint> points{{3, shape_value(3), 25, 1, ShapeBranch::lower},
                                       {12, shape_value(12), 30, 1, ShapeBranch::upper}};
  const ShapeFits fits = fit_slope_against_shape(points);
  EXPECT_FALSE(fits.lower.fit);
  EXPECT_FALSE(fits.combined.fit);
  EXPECT_EQ(fits.combined.points, 2u);
}

TEST(MissedAvalanches, CountsExactlyOnAHandMadeSeries) {
  const std::vector<std::int64_t> sizes{0, 3, 1, 5, 0, 2, 7, 4};
  const std::vector<double> lost{0, 0, 1e-4, 0, 0, 2e-4, 0, std::nan("")};
  const MissedAvalanches m = count_missed_avalanches(sizes, lost, 2);
  EXPECT_EQ(m.avalanches, 4u);  // sizes 3, 5, 2, 7; the NaN mass counts neither way
  EXPECT_EQ(m.missed, 3u);      // 3, 5 and 7 lost no mass
  EXPECT_DOUBLE_EQ(m.fraction(), 0.75);
  EXPECT_EQ(count_missed_avalanches(sizes, lost, 6).missed, 1u);
  EXPECT_THROW(count_missed_avalanches(sizes, lost, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis::db
