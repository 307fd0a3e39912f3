// The agreement rules of the report's table.
#include "analysis/reproduce/agreement.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sandpile::reproduce {
namespace {

TEST(Agreement, ValueWithinTwoCombinedSigmasAgrees) {
  // |21.9 − 21| = 0.9 ≤ 2·√(0.3² + 0.5²) = 1.166
  EXPECT_EQ(compare_value(21.9, 0.3, 21.0, 0.5), Verdict::agree);
  EXPECT_EQ(compare_value(19.0, 0.3, 21.0, 0.5), Verdict::disagree);
  EXPECT_NEAR(deviation_in_sigmas(19.0, 0.3, 21.0, 0.5), -2.0 / std::sqrt(0.34), 1e-12);
}

TEST(Agreement, PrintedDigitAloneSetsTheScaleForExactNumbers) {
  EXPECT_EQ(compare_value(0.17157, 0.0, 0.172, 5e-4), Verdict::agree);
  EXPECT_EQ(compare_value(0.625, 0.0, 1.5335, 5e-5), Verdict::disagree);
  EXPECT_EQ(compare_value(1.0, 0.0, 1.0, 0.0), Verdict::agree);
}

TEST(Agreement, AnErrorTooLargeToTellThePaperFromZeroTestsNothing) {
  EXPECT_EQ(compare_value(-6.8, 324.2, 130, 5), Verdict::undetermined);
  EXPECT_EQ(compare_value(-1.2, 0.2, -1.4, 0.05), Verdict::agree);
}

TEST(Agreement, AWideErrorDoesNotMakeAValueAgree) {
  // The quick report's Φ at N = 15, 25.28 ± 7.65°: within 2σ of 21°, but 2σ = 15° would admit
  // almost any slope.
  EXPECT_EQ(compare_value(25.28, 7.65, 21, 0.5), Verdict::undetermined);
  EXPECT_EQ(compare_value(21.5, 3.1, 21, 0.5), Verdict::agree);  // 2σ = 6.2° ≤ 30 % of 21°
  // The shape slope: a 95 % interval of ±40 around a ≈ 130 decides, one of ±126 does not.
  EXPECT_EQ(compare_value(110, 38.0 / 1.96, 130, 5), Verdict::agree);
  EXPECT_EQ(compare_value(60, 126.0 / 1.96, 130, 5), Verdict::undetermined);
  // A wide interval that excludes the paper's value still refutes it: the quick report's
  // a = −14.9, 95 % [−140.9, 111.1].
  EXPECT_EQ(compare_value(-14.9, 126.0 / 1.96, 130, 5), Verdict::disagree);
}

TEST(Agreement, MissingNumbersAreUndetermined) {
  EXPECT_EQ(compare_value(std::nan(""), 0.1, 21, 0.5), Verdict::undetermined);
  EXPECT_EQ(compare_value(21, std::nan(""), 21, 0.5), Verdict::undetermined);
  EXPECT_EQ(negligible({std::nan(""), 1}, 0.1), Verdict::undetermined);
  EXPECT_EQ(exceeds(1, std::nan(""), 0.1), Verdict::undetermined);
}

TEST(Agreement, IndependenceNeedsTheWholeIntervalWithinTheMargin) {
  EXPECT_EQ(negligible({-0.01, 0.02}, 0.05), Verdict::agree);
  EXPECT_EQ(negligible({0.06, 0.2}, 0.05), Verdict::disagree);
  EXPECT_EQ(negligible({-0.3, -0.06}, 0.05), Verdict::disagree);
  EXPECT_EQ(negligible({0.01, 0.2}, 0.05), Verdict::undetermined);  // a trend, of unknown size
  EXPECT_EQ(negligible({-0.01, 0.02}, std::nan("")), Verdict::undetermined);
}

TEST(Agreement, AnIntervalThatAdmitsALargeTrendDoesNotReproduceIndependence) {
  // The quick report's composite dΦ/dN at 15 → 40 grains: [−0.24, +1.22]°/grain contains 0,
  // and also trends thirty times the 1° over 25 grains the paper could have seen.
  EXPECT_EQ(negligible({-0.2405, 1.2161}, slope_resolution_deg / 25), Verdict::undetermined);
  // The same interval ten times narrower than the margin decides.
  EXPECT_EQ(negligible({-0.001, 0.002}, slope_resolution_deg / 25), Verdict::agree);
}

TEST(Agreement, DecreaseIsReadOffTheIntervalAgainstTheMargin) {
  EXPECT_EQ(decreases({-0.03, -0.01}, 0.005), Verdict::agree);
  EXPECT_EQ(decreases({-0.004, 0.01}, 0.005), Verdict::disagree);  // flat within the margin
  EXPECT_EQ(decreases({0.01, 0.03}, 0.005), Verdict::disagree);    // it grows
  EXPECT_EQ(decreases({-0.26, 0.49}, 1.0 / 60), Verdict::undetermined);
  EXPECT_EQ(decreases({std::nan(""), 0.1}, 0.005), Verdict::undetermined);
}

TEST(Agreement, ExceedsHasThreeAnswers) {
  EXPECT_EQ(exceeds(25, 21, 1.0), Verdict::agree);
  EXPECT_EQ(exceeds(22.5, 21, 1.0), Verdict::undetermined);
  EXPECT_EQ(exceeds(18, 21, 1.0), Verdict::disagree);  // significantly smaller
  // With a margin, "not larger by a visible amount" decides too: 21.2 − 21 + 2·0.3 < 1.
  EXPECT_EQ(exceeds(21.2, 21, 0.3, 1.0), Verdict::disagree);
  EXPECT_EQ(exceeds(21.2, 21, 0.3, 0.0), Verdict::undetermined);
  // The quick report's round grains, 24.60 ± 2.65° at N = 40 and 26.86 ± 0.82° at N = 100.
  EXPECT_EQ(exceeds(24.60, 26.86, std::hypot(2.65, 0.82), 1.0), Verdict::undetermined);
}

TEST(Agreement, MajorityNeedsTheWholeIntervalOnOneSide) {
  EXPECT_EQ(majority(80, 100), Verdict::agree);
  EXPECT_EQ(majority(20, 100), Verdict::disagree);
  EXPECT_EQ(majority(6, 10), Verdict::undetermined);
  EXPECT_EQ(majority(1, 7), Verdict::undetermined);  // too few avalanches
  const auto ci = interval95(1.0, 0.5);
  EXPECT_NEAR(ci.low, 0.02, 1e-12);
  EXPECT_NEAR(ci.high, 1.98, 1e-12);
}

TEST(Agreement, IrregularMeansVaryingTimesOrAmountsOfMassLoss) {
  EXPECT_EQ(irregular_losses(0.0, 0.0, 10), Verdict::disagree);  // a grain every k drops
  EXPECT_EQ(irregular_losses(1.0, 0.1, 10), Verdict::agree);     // Poisson-like times
  EXPECT_EQ(irregular_losses(0.2, 0.9, 10), Verdict::agree);     // avalanches of all sizes
  EXPECT_EQ(irregular_losses(1.0, 1.0, 2), Verdict::undetermined);
}

TEST(Agreement, ClearlyAPowerLawNeedsFitAndBothRivalsBeaten) {
  EXPECT_TRUE(clearly_power_law(0.5, 2.0, 0.01, 1.5, 0.05));
  EXPECT_FALSE(clearly_power_law(0.05, 2.0, 0.01, 1.5, 0.05));  // rejected by the KS test
  EXPECT_FALSE(clearly_power_law(0.5, 2.0, 0.01, 0.3, 0.7));    // log-normal as good
  EXPECT_FALSE(clearly_power_law(0.5, -2.0, 0.01, 1.5, 0.05));  // exponential better
  EXPECT_FALSE(clearly_power_law(std::nan(""), 2.0, 0.01, 1.5, 0.05));
}

TEST(Agreement, ATailTooShortDecidesNothing) {
  EXPECT_EQ(power_law_not_rejected(0.48, 15), Verdict::undetermined);
  EXPECT_EQ(power_law_not_rejected(0.48, 60), Verdict::agree);
  EXPECT_EQ(power_law_not_rejected(0.01, 60), Verdict::disagree);
  // Waiting times: 45 values, neither rejected nor beaten: the quick report's "yes" was only the
  // absence of evidence.
  EXPECT_EQ(not_clearly_power_law(0.42, 0.30, 0.76, -1.35, 0.18, 45), Verdict::undetermined);
  EXPECT_EQ(not_clearly_power_law(0.42, 0.30, 0.76, -1.35, 0.18, 400), Verdict::agree);
  EXPECT_EQ(not_clearly_power_law(0.02, 0.30, 0.76, -1.35, 0.18, 45), Verdict::agree);
  EXPECT_EQ(not_clearly_power_law(0.42, 0.30, 0.76, -2.5, 0.01, 45), Verdict::agree);
  EXPECT_EQ(not_clearly_power_law(0.5, 2.0, 0.01, 1.5, 0.05, 45), Verdict::disagree);
  EXPECT_EQ(not_clearly_power_law(std::nan(""), 2.0, 0.01, 1.5, 0.05, 400), Verdict::undetermined);
}

TEST(Agreement, VerdictTextsAreTheTableCells) {
  EXPECT_EQ(verdict_text(Verdict::agree), "reproduced");
  EXPECT_EQ(verdict_text(Verdict::disagree), "**not reproduced**");
  EXPECT_EQ(verdict_text(Verdict::undetermined), "undetermined");
  EXPECT_EQ(verdict_text(Verdict::erratum), "erratum");
  EXPECT_EQ(verdict_text(Verdict::not_meaningful), "not meaningful");
}

TEST(Agreement, ExceedsOnAPairedIntervalHasThreeAnswers) {
  // Round grains Φ(200) − Φ(400), issue #34: paired 95 % [−0.12, 5.01] is undetermined, though
  // 2.44 ± 0.92° passes the z rule (2.44 > 1.96·0.92).
  EXPECT_EQ(exceeds_interval({-0.12, 5.01}, 1.0), Verdict::undetermined);
  EXPECT_EQ(exceeds(2.44, 0.0, 0.92 * 1.96 / 2, 1.0), Verdict::agree);
  EXPECT_EQ(exceeds_interval({0.3, 5.0}, 1.0), Verdict::agree);
  EXPECT_EQ(exceeds_interval({-2.0, 0.9}, 1.0), Verdict::disagree);
  EXPECT_EQ(exceeds_interval({std::nan(""), 1.0}, 1.0), Verdict::undetermined);
}

TEST(Agreement, APairedSizeDifferenceThatTouchesTheMarginIsUndetermined) {
  // Φ(300) − Φ(1100), issue #34: as two samples 3.22 ± 0.83°, [1.59, 4.85], not reproduced;
  // paired with t(4), [0.55, 5.88], which reaches inside ±1°.
  EXPECT_EQ(negligible(interval95(3.22, 0.83), 1.0), Verdict::disagree);
  EXPECT_EQ(negligible({0.55, 5.88}, 1.0), Verdict::undetermined);
}

TEST(Agreement, DistanceToDecideIsToTheBoundaryTheIntervalMustClear) {
  EXPECT_DOUBLE_EQ(distance_to_decide_negligible(3.22, 1.0), 2.22);  // to lie wholly outside
  EXPECT_DOUBLE_EQ(distance_to_decide_negligible(-0.3, 1.0), 0.7);   // to lie within
  EXPECT_DOUBLE_EQ(distance_to_decide_exceeds(2.44, 1.0), 2.44);     // to clear 0
  EXPECT_DOUBLE_EQ(distance_to_decide_exceeds(0.2, 1.0), 0.8);       // to fall below 1
  EXPECT_TRUE(std::isnan(distance_to_decide_negligible(std::nan(""), 1.0)));
}

}  // namespace
}  // namespace sandpile::reproduce
