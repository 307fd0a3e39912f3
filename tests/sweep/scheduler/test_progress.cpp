// The progress display counts work, not runs: drop k of a heap costs about k grains, so half
// the drops of a run are a quarter of its work, and nothing measured yet gives no ETA.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/scheduler/progress.hpp"

namespace sandpile::scheduler {
namespace {

Progress two_runs_of_ten() {
  return Progress({0, 0, 0, 2, 20, 0}, {{"a", {10, 5, 0}}, {"b", {10, 5, 0}}});
}

TEST(Progress, WorkOfADropGrowsWithTheGrainsInTheHeap) {
  const RunWeight w{10, 5, 0};
  EXPECT_DOUBLE_EQ(w.total(), 5 * 55);
  EXPECT_DOUBLE_EQ(w.drops(0, 5), 5 * 15);
  EXPECT_DOUBLE_EQ(w.drops(5, 10), 5 * 40);
  const RunWeight probe{0, 1, 12.5};
  EXPECT_DOUBLE_EQ(probe.total(), 12.5);
}

TEST(Progress, HalfTheDropsOfARunIsAQuarterOfItsWork) {
  Progress p = two_runs_of_ten();
  EXPECT_DOUBLE_EQ(p.initial_work(), 550);
  p.run_started();
  p.drops_done("a", 5, 0);
  EXPECT_DOUBLE_EQ(p.counts().work_remaining, 550 - 75);
  EXPECT_EQ(p.counts().drops_remaining, 15);
  EXPECT_DOUBLE_EQ(p.session_work(), 75);
}

TEST(Progress, ResumedDropsLeaveTheRemainderButAreNotThisSessionsWork) {
  Progress p = two_runs_of_ten();
  p.run_started();
  p.drops_done("a", 0, 5);
  p.drops_done("a", 1, 0);
  EXPECT_DOUBLE_EQ(p.counts().work_remaining, 550 - 75 - 30);
  EXPECT_DOUBLE_EQ(p.session_work(), 30);
  p.run_finished("a");
  EXPECT_DOUBLE_EQ(p.counts().work_remaining, 275);
}

TEST(Progress, AReleasedRunGivesItsWorkBackAndAFailedOneTakesItsRestAway) {
  Progress p = two_runs_of_ten();
  p.run_started();
  p.drops_done("a", 4, 0);
  p.run_released("a");
  EXPECT_DOUBLE_EQ(p.counts().work_remaining, 550);
  p.run_started();
  p.drops_done("b", 2, 0);
  p.run_failed("b", 8);
  EXPECT_DOUBLE_EQ(p.counts().work_remaining, 275);
  EXPECT_EQ(p.counts().failed, 1);
}

TEST(Progress, TheEtaIsTheRemainingWorkOverTheRateAndUnknownBeforeAnyWork) {
  ProgressCounts c{1, 1, 0, 0, 5, 300};
  EXPECT_NE(progress_line(c, 0, 0, 0).find("ETA ?"), std::string::npos);
  EXPECT_NE(progress_line(c, 2, 10, 0.5).find("ETA 30s"), std::string::npos);
  EXPECT_NE(progress_line(c, 2, 10, 0.5).find("50 % of the work"), std::string::npos);
  c.work_remaining = 0;
  EXPECT_NE(progress_line(c, 2, 10, 1).find("ETA 0s"), std::string::npos);
}

TEST(Progress, DurationsReadInTheLargestUnits) {
  EXPECT_EQ(duration_text(42), "42s");
  EXPECT_EQ(duration_text(185), "3m05s");
  EXPECT_EQ(duration_text(7800), "2h10m");
  EXPECT_EQ(duration_text(4 * 86400 + 3 * 3600), "4d03h");
  EXPECT_EQ(duration_text(std::nan("")), "?");
}

}  // namespace
}  // namespace sandpile::scheduler
