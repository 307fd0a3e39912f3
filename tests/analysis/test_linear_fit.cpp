// The straight-line fit against the NIST StRD "Norris" linear regression data set, to the
// certified digits, plus the weighted-fit conventions.
#include "analysis/linear_fit.hpp"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

// NIST/ITL StRD, dataset Norris (Norris, J., NIST, "Calibration of Ozone Monitors"), 36
// observations, lower difficulty:
// https://www.itl.nist.gov/div898/strd/lls/data/LINKS/DATA/Norris.dat
constexpr std::array<double, 36> norris_y{
    0.1, 338.8, 118.1, 888.0, 9.2,   228.1, 668.5, 998.5, 449.1, 778.9, 559.2, 0.3,
    0.1, 778.1, 668.8, 339.3, 448.9, 10.8,  557.7, 228.3, 998.0, 888.8, 119.6, 0.3,
    0.6, 557.6, 339.3, 888.0, 998.5, 778.9, 10.2,  117.6, 228.9, 668.4, 449.2, 0.2};
constexpr std::array<double, 36> norris_x{
    0.2, 337.4, 118.2, 884.6, 10.1,  226.5, 666.3, 996.3, 448.6, 777.0, 558.2, 0.4,
    0.6, 775.5, 666.9, 338.0, 447.5, 11.6,  556.0, 228.1, 995.8, 887.6, 120.2, 0.3,
    0.3, 556.8, 339.1, 887.2, 999.0, 779.0, 11.1,  118.3, 229.2, 669.1, 448.9, 0.5};

// Certified values (15 significant digits) from the same page.
constexpr double certified_b0 = -0.262323073774029;
constexpr double certified_b0_sd = 0.232818234301152;
constexpr double certified_b1 = 1.00211681802045;
constexpr double certified_b1_sd = 0.429796848199937e-03;
constexpr double certified_residual_sd = 0.884796396144373;
constexpr double certified_r_squared = 0.999993745883712;
constexpr double certified_residual_ss = 26.6173985294224;

// Agreement to the 15 certified digits, allowing the last to differ by rounding.
void expect_certified(double value, double certified) {
  EXPECT_NEAR(value, certified, 2e-14 * std::abs(certified)) << "certified " << certified;
}

TEST(LinearFit, NorrisUnweightedMatchesCertifiedValues) {
  const LinearFit fit = fit_line(norris_x, norris_y);
  expect_certified(fit.intercept, certified_b0);
  expect_certified(fit.slope, certified_b1);
  expect_certified(fit.intercept_error, certified_b0_sd);
  expect_certified(fit.slope_error, certified_b1_sd);
  expect_certified(fit.residual_sd, certified_residual_sd);
  expect_certified(fit.chi2, certified_residual_ss);
  EXPECT_NEAR(fit.r_squared, certified_r_squared, 1e-15);
  EXPECT_EQ(fit.dof, 34u);
}

TEST(LinearFit, NorrisWithUnitRelativeWeightsMatchesCertifiedValues) {
  const std::vector<double> w(36, 1.0);
  const LinearFit fit = fit_line_weighted(norris_x, norris_y, w, WeightScale::relative);
  expect_certified(fit.intercept, certified_b0);
  expect_certified(fit.slope, certified_b1);
  expect_certified(fit.intercept_error, certified_b0_sd);
  expect_certified(fit.slope_error, certified_b1_sd);
  expect_certified(fit.residual_sd, certified_residual_sd);
  EXPECT_NEAR(fit.r_squared, certified_r_squared, 1e-15);
}

TEST(LinearFit, NorrisWithAbsoluteWeightsUsesTheStatedErrors) {
  // σ_i = the certified residual scatter for every point: the absolute covariance then equals
  // the certified one, because χ²/dof is then exactly 1 by construction of the weights.
  const double s = certified_residual_sd;
  const std::vector<double> w(36, 1.0 / (s * s));
  const LinearFit fit = fit_line_weighted(norris_x, norris_y, w, WeightScale::absolute);
  EXPECT_NEAR(fit.slope_error, certified_b1_sd, 1e-12 * certified_b1_sd);
  EXPECT_NEAR(fit.intercept_error, certified_b0_sd, 1e-12 * certified_b0_sd);
  EXPECT_NEAR(fit.chi2 / fit.dof, 1.0, 1e-12);
}

TEST(LinearFit, ConfidenceIntervalsUseStudentT) {
  const LinearFit fit = fit_line(norris_x, norris_y);
  const double t34 = 2.032244509317718;  // t_{0.975} with 34 dof
  EXPECT_NEAR(fit.slope_ci95.high - fit.slope, t34 * certified_b1_sd, 1e-12);
  EXPECT_NEAR(fit.intercept - fit.intercept_ci95.low, t34 * certified_b0_sd, 1e-12);
}

TEST(LinearFit, IntegerWeightsEqualRepeatedPoints) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0.1, 1.3, 1.9, 3.2, 3.8};
  const std::vector<double> w{1, 3, 1, 2, 1};
  std::vector<double> xr, yr;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < w[i]; ++k) xr.push_back(x[i]), yr.push_back(y[i]);
  const LinearFit weighted = fit_line_weighted(x, y, w);
  const LinearFit repeated = fit_line(xr, yr);
  EXPECT_NEAR(weighted.slope, repeated.slope, 1e-14);
  EXPECT_NEAR(weighted.intercept, repeated.intercept, 1e-14);
  EXPECT_NEAR(weighted.chi2, repeated.chi2, 1e-14);
}

TEST(LinearFit, PredictionErrorFollowsTheCovariance) {
  const LinearFit fit = fit_line(norris_x, norris_y);
  EXPECT_NEAR(fit.prediction_error(0.0), fit.intercept_error, 1e-15);
  // Smallest near the weighted centre of x, where slope and intercept errors cancel.
  const double x_bar = -fit.covariance / (fit.slope_error * fit.slope_error);
  EXPECT_LT(fit.prediction_error(x_bar), fit.prediction_error(0.0));
  EXPECT_LT(fit.prediction_error(x_bar), fit.prediction_error(1000.0));
}

TEST(LinearFit, RejectsDegenerateInput) {
  const std::vector<double> two{1, 2}, three{1, 2, 3}, same{1, 1, 1};
  EXPECT_THROW(fit_line(two, two), std::invalid_argument);
  EXPECT_THROW(fit_line(three, two), std::invalid_argument);
  EXPECT_THROW(fit_line(same, three), std::invalid_argument);
  const std::vector<double> bad{1, -1, 1};
  EXPECT_THROW(fit_line_weighted(three, three, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
