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

TEST(Agreement, MissingNumbersAreUndetermined) {
  EXPECT_EQ(compare_value(std::nan(""), 0.1, 21, 0.5), Verdict::undetermined);
  EXPECT_EQ(compare_value(21, std::nan(""), 21, 0.5), Verdict::undetermined);
  EXPECT_EQ(interval_contains({std::nan(""), 1}, 0), Verdict::undetermined);
  EXPECT_EQ(exceeds(1, std::nan(""), 0.1), Verdict::undetermined);
}

TEST(Agreement, IndependenceAndDecreaseAreReadOffTheInterval) {
  EXPECT_EQ(interval_contains({-0.01, 0.02}, 0), Verdict::agree);
  EXPECT_EQ(interval_contains({0.001, 0.02}, 0), Verdict::disagree);
  EXPECT_EQ(interval_below({-0.03, -0.01}, 0), Verdict::agree);
  EXPECT_EQ(interval_below({-0.03, 0.01}, 0), Verdict::disagree);
}

TEST(Agreement, ExceedsNeedsMoreThanTwoSigmas) {
  EXPECT_EQ(exceeds(25, 21, 1.0), Verdict::agree);
  EXPECT_EQ(exceeds(22.5, 21, 1.0), Verdict::disagree);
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

TEST(Agreement, VerdictTextsAreTheTableCells) {
  EXPECT_EQ(verdict_text(Verdict::agree), "yes");
  EXPECT_EQ(verdict_text(Verdict::disagree), "**no**");
  EXPECT_EQ(verdict_text(Verdict::undetermined), "n/a");
}

}  // namespace
}  // namespace sandpile::reproduce
