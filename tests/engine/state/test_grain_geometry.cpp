// Pins Eq. 14–17: the printed values of S, the peak, both inverse branches, and the density rule
// against both printed branches of Eq. 17 (the second in the corrected form of SPEC 8.4).
#include "engine/state/grain_builder.hpp"
#include "engine/state/grain_geometry.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

TEST(Shape, ValuesPrintedInThePaper) {
  EXPECT_NEAR(shape_value(2.0), 0.1716, 5e-5);  // "no particles with S < 0.172"
  EXPECT_NEAR(shape_value(4.0), 0.2164, 5e-5);  // the grains of sections 2–3
  EXPECT_NEAR(shape_value(2.0), 1.0 - 2.0 / (std::numbers::sqrt2 + 1.0), 1e-15);
}

TEST(Shape, PeakIsAtTheCrossingOfEquation15) {
  EXPECT_NEAR(shape_peak_ratio, 9.657, 5e-4);
  EXPECT_NEAR(shape_peak_value(), 0.2555, 5e-5);
  for (double a : {2.0, 4.0, 9.0, 9.65, 9.66, 10.0, 20.0, 100.0})
    EXPECT_LE(shape_value(a), shape_peak_value() + 1e-15) << "L/r = " << a;
  EXPECT_LT(shape_value(shape_peak_ratio - 1e-3), shape_peak_value());
  EXPECT_LT(shape_value(shape_peak_ratio + 1e-3), shape_peak_value());
}

TEST(Shape, RisesOnTheLowerBranchAndFallsToZeroOnTheUpper) {
  double previous = 0;
  for (double a = 2.0; a <= shape_peak_ratio; a += 0.25) {
    EXPECT_GT(shape_value(a), previous);
    previous = shape_value(a);
  }
  EXPECT_LT(shape_value(1e3), 3e-3);
  EXPECT_LT(shape_value(1e6), 3e-6);
  EXPECT_GT(shape_value(1e6), 0.0);
}

TEST(Shape, BranchOfARatio) {
  EXPECT_EQ(shape_branch(4.0), ShapeBranch::lower);
  EXPECT_EQ(shape_branch(shape_peak_ratio), ShapeBranch::lower);
  EXPECT_EQ(shape_branch(12.0), ShapeBranch::upper);
  EXPECT_THROW(shape_branch(1.9), std::invalid_argument);
}

TEST(Shape, InverseRoundTripsOnBothBranches) {
  for (double a : {2.0, 2.5, 4.0, 7.0, 9.0, shape_peak_ratio}) {
    const auto back = ratio_for_shape(shape_value(a), ShapeBranch::lower);
    ASSERT_TRUE(back.has_value()) << a;
    EXPECT_NEAR(*back, a, 1e-9 * a) << a;
  }
  for (double a : {shape_peak_ratio, 10.0, 15.0, 40.0, 1e3}) {
    const auto back = ratio_for_shape(shape_value(a), ShapeBranch::upper);
    ASSERT_TRUE(back.has_value()) << a;
    EXPECT_NEAR(*back, a, 1e-9 * a) << a;
  }
}

TEST(Shape, EachShapeBelowThePeakHasTwoGrains) {
  const double s = 0.2;
  const auto lower = ratio_for_shape(s, ShapeBranch::lower);
  const auto upper = ratio_for_shape(s, ShapeBranch::upper);
  ASSERT_TRUE(lower && upper);
  EXPECT_LT(*lower, shape_peak_ratio);
  EXPECT_GT(*upper, shape_peak_ratio);
  EXPECT_NEAR(shape_value(*lower), s, 1e-14);
  EXPECT_NEAR(shape_value(*upper), s, 1e-14);
}

TEST(Shape, InverseRefusesShapesNoGrainHas) {
  EXPECT_FALSE(ratio_for_shape(0.26, ShapeBranch::lower));
  EXPECT_FALSE(ratio_for_shape(0.26, ShapeBranch::upper));
  EXPECT_FALSE(ratio_for_shape(0.0, ShapeBranch::upper));
  EXPECT_FALSE(ratio_for_shape(-0.1, ShapeBranch::upper));
  EXPECT_FALSE(ratio_for_shape(0.17, ShapeBranch::lower));  // below S(2) = 0.1716
  EXPECT_TRUE(ratio_for_shape(0.17, ShapeBranch::upper));
}

TEST(Shape, DiskAreaOfTheFiveDiskGrain) {
  const double L = 3e-3;  // m, the paper's L
  const double r = L / 4, rm = L / std::numbers::sqrt2 - r;
  EXPECT_NEAR(grain_disk_area(4.0, L), std::numbers::pi * (4 * r * r + rm * rm), 1e-20);
  // At L/r = 2 the corner disks touch and the centre disk has radius (√2 − 1)·r.
  EXPECT_NEAR(grain_disk_area(2.0, 1.0),
              std::numbers::pi * (4 * 0.25 + std::pow(1 / std::numbers::sqrt2 - 0.5, 2)), 1e-15);
}

// The builder and the density rule share Eq. 1: the grain it builds weighs ρ·A.
TEST(Shape, TheBuiltGrainHasTheMassOfItsDiskArea) {
  for (double a : {2.0, 4.0, 9.657, 50.0}) {
    World w;
    add_composite_grain(w, {{0, 0}, 3e-3, 3e-3 / a, 0, {0, 0}, 0}, 2.65);
    EXPECT_NEAR(w.grains[0].mass_kg, 2.65 * grain_disk_area(a, 3e-3), 1e-18) << "L/r = " << a;
  }
}

TEST(Shape, DensityRuleKeepsTheGrainMass) {
  const double rho0 = 2500, L = 3e-3;
  for (double a : {2.0, 3.0, 6.0, 9.657, 15.0, 50.0}) {
    const double rho = density_for_constant_mass(rho0, 4.0, a);
    EXPECT_NEAR(rho * grain_disk_area(a, L), rho0 * grain_disk_area(4.0, L), 1e-12 * rho0 * L * L);
  }
  EXPECT_DOUBLE_EQ(density_for_constant_mass(rho0, 4.0, 4.0), rho0);
}

// Eq. 17, first branch exactly as printed: valid for L/r >= a_Sm.
double printed_upper_branch(double rho0, double s0, double s) {
  return rho0 * (2 - s) * (2 - s) / ((2 - s0) * (2 - s0)) * (4 * s0 * s0 - 4 * s0 + 2) /
         (4 * s * s - 4 * s + 2);
}

// Eq. 17, second branch as corrected in SPEC 8.4: valid for L/r <= a_Sm.
double corrected_lower_branch(double rho0, double s0, double s) {
  const double r2 = std::numbers::sqrt2;
  auto p = [&](double x) { return 16 * x * x + (12 * r2 - 24) * x + 15 - 10 * r2; };
  return rho0 * s * s * p(s0) / (s0 * s0 * p(s));
}

TEST(Shape, DensityRuleEqualsTheUpperBranchOfEquation17AsPrinted) {
  const double rho0 = 1.0;
  for (double a0 : {10.0, 14.0, 30.0})
    for (double a : {shape_peak_ratio, 11.0, 20.0, 80.0})
      EXPECT_NEAR(density_for_constant_mass(rho0, a0, a),
                  printed_upper_branch(rho0, shape_value(a0), shape_value(a)), 1e-12)
          << a0 << " -> " << a;
}

TEST(Shape, DensityRuleEqualsTheCorrectedLowerBranchOfEquation17) {
  const double rho0 = 1.0;
  for (double a0 : {2.0, 4.0, 8.0})
    for (double a : {2.0, 3.0, 5.0, 9.0, shape_peak_ratio})
      EXPECT_NEAR(density_for_constant_mass(rho0, a0, a),
                  corrected_lower_branch(rho0, shape_value(a0), shape_value(a)), 1e-12)
          << a0 << " -> " << a;
}

TEST(Shape, GarbledLowerBranchAsPrintedIsNotTheAreaRule) {
  // The printed second branch of Eq. 17; SPEC 8.4 says it is garbled. If this ever matched,
  // the correction would be wrong, so it is pinned as different.
  const double r2 = std::numbers::sqrt2;
  auto printed = [&](double s0, double s) {
    return (4 * s * s - 16 * s0 * s0 + (12 * r2 - 24) * s0 + 15 - 10 * r2) /
           (4 * s0 * s0 - 16 * s * s + (12 * r2 - 24) * s + 15 - 10 * r2);
  };
  const double s0 = shape_value(4.0), s = shape_value(3.0);
  EXPECT_GT(std::abs(printed(s0, s) - density_for_constant_mass(1.0, 4.0, 3.0)), 1e-2);
}

TEST(Shape, RejectsRatiosBelowTwo) {
  EXPECT_THROW(shape_value(1.5), std::invalid_argument);
  EXPECT_THROW(grain_disk_area(std::nan(""), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
