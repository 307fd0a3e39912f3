// Waiting times between avalanches on a hand-made series of per-drop sizes.
#include "analysis/waiting_times.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

TEST(WaitingTimes, DropsBetweenAvalanchesAtOrAboveTheThreshold) {
  //                                  0  1  2  3  4  5  6  7  8  9
  const std::vector<std::int64_t> sizes{0, 5, 0, 0, 2, 7, 0, 0, 0, 5};
  EXPECT_EQ(waiting_times(sizes, 5), (std::vector<std::int64_t>{4, 4}));     // drops 1, 5, 9
  EXPECT_EQ(waiting_times(sizes, 2), (std::vector<std::int64_t>{3, 1, 4}));  // drops 1, 4, 5, 9
  EXPECT_EQ(waiting_times(sizes, 1), (std::vector<std::int64_t>{3, 1, 4}));
  EXPECT_TRUE(waiting_times(sizes, 7).empty());  // one event: no interval
  EXPECT_TRUE(waiting_times(sizes, 8).empty());
}

TEST(WaitingTimes, RealValuedMeasure) {
  const std::vector<double> slope_change{0.1, 0.6, 0.0, 0.5, 0.49, 0.5};
  EXPECT_EQ(waiting_times(slope_change, 0.5), (std::vector<std::int64_t>{2, 2}));
}

TEST(WaitingTimes, ThresholdMustSelectEvents) {
  const std::vector<std::int64_t> sizes{1, 2};
  EXPECT_THROW(waiting_times(sizes, 0), std::invalid_argument);
  const std::vector<double> measure{1.0};
  EXPECT_THROW(waiting_times(measure, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
