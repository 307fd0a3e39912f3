// The measures of the accuracy probes (engine/measure/): restitution from the velocities before
// and after, its analytic value, energy drift, and the state between two steps.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/measure/energy_drift.hpp"
#include "engine/measure/restitution.hpp"
#include "engine/measure/state_interpolation.hpp"
#include "engine/state/grain_builder.hpp"

namespace sandpile {
namespace {

TEST(ProbeMeasures, RestitutionIsTheRatioOfNormalSpeedsWhateverTheTangentialMotion) {
  // Closing at 0.2 m/s along x, separating at 0.1 m/s; the y components are tangential.
  TwoDiskMotion m{{0, 0}, {3e-3, 0}, {0.1, 0.3}, {-0.1, 0}, {-0.05, 0.02}, {0.05, -0.7}};
  EXPECT_NEAR(measured_restitution(m), 0.5, 1e-15);
  // The same collision along a rotated line of centres.
  const double c = std::cos(0.7), s = std::sin(0.7);
  auto turn = [&](Eigen::Vector2d v) {
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  };
  TwoDiskMotion r{turn(m.x1),        turn(m.x2),       turn(m.v1_before),
                  turn(m.v2_before), turn(m.v1_after), turn(m.v2_after)};
  EXPECT_NEAR(measured_restitution(r), 0.5, 1e-12);
  // Disks that do not approach have no collision to measure.
  TwoDiskMotion apart = m;
  apart.v1_before = {-0.1, 0};
  EXPECT_TRUE(std::isnan(measured_restitution(apart)));
}

TEST(ProbeMeasures, AnalyticRestitutionOfThePaperPairAndItsLimits) {
  Material mat;
  const double m_eff = disk_mass(1.5e-3, mat.density) / 2;
  // SPEC 2.2: two 1.5 mm disks with Y = 1e4 kg/s², γ = 1.5e4 1/s give e = 0.477.
  EXPECT_NEAR(analytic_restitution(mat, m_eff), 0.477, 5e-4);
  Material elastic = mat;
  elastic.normal_damping = 0;
  EXPECT_DOUBLE_EQ(analytic_restitution(elastic, m_eff), 1.0);
  Material overdamped = mat;
  overdamped.normal_damping = 3 * std::sqrt(mat.normal_stiffness / m_eff);
  EXPECT_EQ(analytic_restitution(overdamped, m_eff), 0.0);
}

TEST(ProbeMeasures, EnergyDriftKeepsTheNetChangeAndTheWorstExcursion) {
  EnergyDrift drift(-2.0);  // relative to |E0|, so a negative E0 (bound system) works too
  drift.sample(-2.2);
  drift.sample(-1.9);
  EXPECT_NEAR(drift.final_relative(), 0.05, 1e-14);
  EXPECT_NEAR(drift.max_relative(), 0.1, 1e-14);
}

TEST(ProbeMeasures, InterpolationBetweenStepsIsExactForCubicMotion) {
  // x(t) = 1 + 2t − 3t² + 0.5t³ per coordinate (scaled differently in y).
  auto x = [](double t) { return 1 + 2 * t - 3 * t * t + 0.5 * t * t * t; };
  auto v = [](double t) { return 2 - 6 * t + 1.5 * t * t; };
  auto state = [&](double t) {
    DiskStates s;
    s.position.resize(2, 1), s.velocity.resize(2, 1);
    s.position << x(t), 2 * x(t);
    s.velocity << v(t), 2 * v(t);
    return s;
  };
  const DiskStates mid = interpolate_states(state(0.2), 0.2, state(0.5), 0.5, 0.37);
  EXPECT_NEAR(mid.position(0, 0), x(0.37), 1e-14);
  EXPECT_NEAR(mid.position(1, 0), 2 * x(0.37), 1e-14);
  EXPECT_NEAR(mid.velocity(0, 0), v(0.37), 1e-13);
  DiskStates other = state(0.5);
  other.position.resize(2, 2), other.velocity.resize(2, 2);
  EXPECT_THROW(interpolate_states(state(0.2), 0.2, other, 0.5, 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile
