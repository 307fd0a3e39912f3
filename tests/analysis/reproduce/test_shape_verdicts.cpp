// Fig. 11's qualitative rows on constructed slopes whose answer is known, among them the quick
// report's numbers, which the old two-way rules passed although they decide nothing.
#include "analysis/reproduce/shape_verdicts.hpp"
#include "engine/state/grain_geometry.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace sandpile::reproduce {
namespace {

using analysis::db::ShapePoint;

ShapePoint at(double l_over_r, double slope, double error) {
  return {l_over_r, shape_value(l_over_r), slope, error, shape_branch(l_over_r)};
}

// REPORT-quick.md at model version 4: six shapes of 16 grains, three seeds.
std::vector<ShapePoint> quick_points() {
  return {at(2.5, 22.32, 1.09),   at(4, 24.07, 6.52),  at(6, 21.31, 1.92),
          at(9.657, 24.68, 3.77), at(12, 27.93, 2.10), at(16, 26.50, 2.26)};
}

TEST(ShapeVerdicts, LargestAtPeakIsUndeterminedWhenAnotherShapeIsSteeperWithinErrors) {
  // L/r = 12 is the largest, 27.93 ± 2.10° against 24.68 ± 3.77° at S_m: 3.25° < 2σ = 8.6°.
  EXPECT_EQ(largest_at_peak(quick_points()), Verdict::undetermined);
}

TEST(ShapeVerdicts, LargestAtPeakDecidesWithSmallErrors) {
  std::vector<ShapePoint> peak_highest{at(4, 20, 0.3), at(9.657, 24, 0.3), at(16, 18, 0.3)};
  EXPECT_EQ(largest_at_peak(peak_highest), Verdict::agree);
  std::vector<ShapePoint> other_highest{at(4, 20, 0.3), at(9.657, 24, 0.3), at(12, 27, 0.3)};
  EXPECT_EQ(largest_at_peak(other_highest), Verdict::disagree);
  std::vector<ShapePoint> no_peak{at(4, 20, 0.3), at(12, 27, 0.3)};
  EXPECT_EQ(largest_at_peak(no_peak), Verdict::undetermined);
}

TEST(ShapeVerdicts, RoundGrainsSteeperThanEveryShapeAreNotBelowThemYetUndecided) {
  // Round grains 36.11 ± 8.12°, above every shape but within 2σ of each: undetermined, where the
  // old rule said "between" (yes).
  const BetweenCount c = between_round_and_peak(quick_points(), 36.11, 8.12);
  EXPECT_EQ(c.verdict, Verdict::undetermined);
  EXPECT_EQ(c.above_round, 0);
  EXPECT_EQ(c.below_round, 0);
}

TEST(ShapeVerdicts, BetweenDecidesWithSmallErrors) {
  std::vector<ShapePoint> points{at(4, 21, 0.4), at(9.657, 24, 0.4), at(16, 20, 0.4)};
  EXPECT_EQ(between_round_and_peak(points, 16, 0.5).verdict, Verdict::agree);
  const BetweenCount steeper_round = between_round_and_peak(points, 30, 0.5);
  EXPECT_EQ(steeper_round.verdict, Verdict::disagree);
  EXPECT_EQ(steeper_round.below_round, 3);
  EXPECT_EQ(between_round_and_peak(points, std::nan(""), 0.5).verdict, Verdict::undetermined);
}

TEST(ShapeVerdicts, BandNeedsEveryIntervalInsideOrOneWhollyOutside) {
  std::vector<ShapePoint> inside{at(4, 18, 0.5), at(9.657, 22, 0.5)};
  EXPECT_EQ(within_band(inside, 13, 23, 0.5).verdict, Verdict::agree);
  std::vector<ShapePoint> straddles{at(4, 18, 0.5), at(9.657, 24.5, 1.0)};
  EXPECT_EQ(within_band(straddles, 13, 23, 0.5).verdict, Verdict::undetermined);
  std::vector<ShapePoint> outside{at(4, 18, 0.5), at(9.657, 27.93, 1.0)};
  const BandCount c = within_band(outside, 13, 23, 0.5);
  EXPECT_EQ(c.verdict, Verdict::disagree);
  EXPECT_EQ(c.inside, 1);
  EXPECT_EQ(c.outside, 1);
  EXPECT_EQ(within_band({}, 13, 23, 0.5).verdict, Verdict::undetermined);
}

TEST(ShapeVerdicts, ALineFitsOnlyWhereABendOfADegreeWouldShow) {
  EXPECT_EQ(line_verdict(4.6e-14, 1.9), Verdict::disagree);  // the medium variant's nine shapes
  EXPECT_EQ(line_verdict(0.3, 0.6), Verdict::agree);
  EXPECT_EQ(line_verdict(0.3, 9.1), Verdict::undetermined);  // the quick variant's wide errors
  EXPECT_EQ(line_verdict(0.03, 0.6), Verdict::undetermined);
  EXPECT_EQ(line_verdict(std::nan(""), 0.6), Verdict::undetermined);
}

}  // namespace
}  // namespace sandpile::reproduce
