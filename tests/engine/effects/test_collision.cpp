// Head-on collisions of two disks: the restitution coefficient of the linear spring–dashpot
// with damping along the normal is exp(−γ t_c/2), t_c = π/ω_d (SPEC 2.2, 8.1).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/integrate/time_step.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

double analytic_restitution(const Material& m, double m_eff) {
  const double w0 = std::sqrt(m.normal_stiffness / m_eff);
  const double beta = m.normal_damping / 2;
  return std::exp(-beta * M_PI / std::sqrt(w0 * w0 - beta * beta));
}

// Restitution of a head-on collision; the gap (in units of r1) sets where in a step the
// contact begins.
double measured_restitution(const std::string& integrator, double speed, double r1, double r2,
                            double gap_over_r, double steps_per_contact = 20, double dt = 0) {
  auto c = test::disk_scene(0, integrator);
  c.steps_per_contact = steps_per_contact;
  if (dt > 0) c.dt_s = dt;
  const double gap = gap_over_r * r1;
  c.bodies = {test::disk_at(0, 0, r1, speed / 2), test::disk_at(r1 + r2 + gap, 0, r2, -speed / 2)};
  auto run = make_runner(c);
  test::run_for(*run, gap / speed + 3 * M_PI / 2e4);
  const auto& v = run->world().disks.velocity;
  return (v(0, 1) - v(0, 0)) / speed;
}

class Restitution : public ::testing::TestWithParam<double> {};

// Two equal disks at the step t_c/20 of this very pair: the contact lasts a whole number of
// steps, the touch-down and lift-off errors cancel, and gear6 is within 0.06 %.
TEST_P(Restitution, EqualDisksMatchTheAnalyticValueWithinHalfPercentAtTwentyStepsPerContact) {
  const double speed = GetParam(), r = 1.5e-3;
  Material mat;
  const PairKind pair{"", mat.normal_stiffness, mat.normal_damping, disk_mass(r, mat.density) / 2};
  const double expected = analytic_restitution(mat, pair.effective_mass);
  EXPECT_NEAR(measured_restitution("gear6", speed, r, r, 0.137, 20, pair.contact_time() / 20),
              expected, 0.005 * expected)
      << speed << " m/s";
}

INSTANTIATE_TEST_SUITE_P(ImpactSpeeds, Restitution, ::testing::Values(0.01, 0.1, 1.0));

// In general a contact is no whole number of steps, and the jump of the damping force at
// touch-down and lift-off makes each collision's restitution depend on where in a step it
// begins: about ±0.4 γ dt. Measured over 40 phases at the default step (gear6, disks of 1 and
// 2 mm): worst 2.7 %, mean −0.05 %. The error is unbiased, which is what a pile averages, and
// shrinks with the step: 0.9 % at t_c/60, 0.44 % at t_c/140 (studies/accuracy).
TEST(Restitution, AnyPairIsUnbiasedOverContactPhasesAtTheDefaultStep) {
  Material mat;
  const double r1 = 1e-3, r2 = 2e-3;
  const double m1 = disk_mass(r1, mat.density), m2 = disk_mass(r2, mat.density);
  const double expected = analytic_restitution(mat, m1 * m2 / (m1 + m2));
  double sum = 0, worst = 0;
  const int phases = 40;
  for (int k = 0; k < phases; ++k) {
    const double err =
        measured_restitution("gear6", 0.1, r1, r2, 0.1 + 0.1 * k / phases) / expected - 1;
    sum += err;
    worst = std::max(worst, std::abs(err));
  }
  EXPECT_LT(std::abs(sum / phases), 0.002);
  EXPECT_LT(worst, 0.03);
  EXPECT_GT(worst, 0.002);  // the phase error is real: if it vanished, this note is stale
}

TEST(Restitution, VerletConvergesToTheAnalyticValueAtFinerSteps) {
  Material mat;
  const double r = 1.5e-3;
  const double expected = analytic_restitution(mat, disk_mass(r, mat.density) / 2);
  EXPECT_GT(std::abs(measured_restitution("verlet", 0.1, r, r, 0.137, 20) / expected - 1), 0.005);
  EXPECT_NEAR(measured_restitution("verlet", 0.1, r, r, 0.137, 400), expected, 0.005 * expected);
}

}  // namespace
}  // namespace sandpile
