// Log bins over integers and the least-squares slope the paper used.
#include "analysis/log_binning.hpp"

#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"

namespace sandpile::analysis {
namespace {

TEST(LogBinning, BinsCoverEveryIntegerOnceAndCountEveryValue) {
  std::vector<std::int64_t> data;
  for (std::int64_t x = 1; x <= 1000; ++x) data.push_back(x);
  data.push_back(0);  // below min_value: ignored
  const auto bins = log_binned_histogram(data, 5.0);
  ASSERT_FALSE(bins.empty());
  EXPECT_EQ(bins.front().first, 1);
  std::int64_t total = 0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (i > 0) {
      EXPECT_EQ(bins[i].first, bins[i - 1].last + 1);
    }
    EXPECT_GE(bins[i].last, bins[i].first);
    total += bins[i].count;
    // Uniform data: one value per integer, so the density is 1/n in every full bin.
    if (bins[i].last <= 1000) {
      EXPECT_NEAR(bins[i].density, 1.0 / 1000, 1e-15);
    }
  }
  EXPECT_EQ(total, 1000);
  EXPECT_GE(bins.back().last, 1000);
}

TEST(LogBinning, EdgesAreGeometricOnceWiderThanOne) {
  const std::vector<std::int64_t> data{1, 10000};
  const auto bins = log_binned_histogram(data, 2.0);  // edges 1, ⌈√10⌉ = 4, 10, 32, 100, …
  ASSERT_GE(bins.size(), 4u);
  EXPECT_EQ(bins[0].last, 3);
  EXPECT_EQ(bins[1].last, 9);
  EXPECT_EQ(bins[2].last, 31);
  EXPECT_EQ(bins[1].count, 0);  // gaps stay visible
}

TEST(LogBinning, SlopeOfAPowerLawIsNearMinusAlpha) {
  const DiscretePowerLaw law(2.5, 1);
  Rng rng = make_rng(3);
  std::vector<std::int64_t> data(200000);
  law.sample(rng.get(), data);
  const auto slope = log_log_slope(log_binned_histogram(data, 5.0));
  ASSERT_TRUE(slope.ok);
  // Sparse far bins bias the least-squares slope; it is only roughly the exponent.
  EXPECT_NEAR(slope.slope, -2.5, 0.3);
  EXPECT_GT(slope.slope_error, 0.0);
}

TEST(LogBinning, TooFewBinsForASlope) {
  const std::vector<std::int64_t> data{1, 1, 2};
  EXPECT_FALSE(log_log_slope(log_binned_histogram(data)).ok);
  EXPECT_THROW(log_binned_histogram(data, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
