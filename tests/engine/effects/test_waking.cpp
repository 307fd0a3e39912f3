// A woken disk starts from rest, as it fell asleep: its first step depends only on the forces
// of that step, whatever its force slot gathered while it slept (issue 23: the reactions of
// the awake disks on a sleeper pile up in its slot, and Verlet's first half-kick applied them).
#include <gtest/gtest.h>

#include "engine/integrate/gear.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// The velocity factor of a first step from rest, v = factor · dt/2 · a: the corrector's c_1
// for Gear (the higher derivatives are zero), 1 for Verlet (its two half-kicks, the first
// with no force).
double first_step_factor(const IntegratorChoice& c) {
  if (c.kind == IntegratorKind::verlet) return 1.0;
  switch (c.translation_values) {
    case 3:
      return gear_coefficients<3>()[1];
    case 4:
      return gear_coefficients<4>()[1];
    case 5:
      return gear_coefficients<5>()[1];
    default:
      return gear_coefficients<6>()[1];
  }
}

// Advances one step and checks every disk that was at rest before it and moves after it:
// its velocity is the factor × dt/2 × this step's force over its mass. Returns how many.
int check_first_steps(Runner& run) {
  const auto& d = run.world().disks;
  const Eigen::Matrix2Xd before = d.velocity;
  run.advance(1);
  const double factor = first_step_factor(run.config().integrator);
  int started = 0;
  for (Eigen::Index k = 0; k < before.cols(); ++k) {
    if (!before.col(k).isZero(0.0) || d.velocity.col(k).isZero(0.0)) continue;
    ++started;
    const Eigen::Vector2d expected = factor * 0.5 * run.dt() * d.inv_mass[k] * d.force.col(k);
    EXPECT_LE((d.velocity.col(k) - expected).norm(), 1e-9 * expected.norm() + 1e-15)
        << "disk " << k << " at t = " << run.world().time_s << " s";
  }
  return started;
}

// Three disks dropped into a column in a box: A falls asleep on the floor (at 4 ms), B lands
// on it and wakes it (14 ms), both fall asleep again, A first with B pressing on it (38 ms),
// and C lands on B and wakes both (40 ms). The column is exactly vertical: every force is
// along y.
SceneConfig column(const std::string& integrator) {
  auto c = test::disk_scene(effect_gravity | effect_walls | effect_sleeping, integrator);
  const double r = 1.5e-3, x = 0.05;
  c.bodies = {test::disk_at(x, r, r), test::disk_at(x, 3 * r + 1e-3, r),
              test::disk_at(x, 5 * r + 8e-3, r)};
  // No speed wakes A or B: a load of 3 weights does, and B resting on A is one.
  SleepParams& sleep = params_of<Sleeping>(c);
  sleep.wake_speed_m_s = sleep.leave_speed_m_s = sleep.slide_speed_m_s = 10;
  sleep.wake_force_factor = 3;
  return c;
}

TEST(Waking, AWokenDisksFirstStepDependsOnlyOnThatStepsForce) {
  for (const auto* name : test::all_integrators) {
    SCOPED_TRACE(name);
    auto run = make_runner(column(name));
    const double end = 0.08;
    int started = 0;
    while (run->world().time_s < end) started += check_first_steps(*run);
    EXPECT_GE(started, 4);
  }
}

// A state saved with sleepers, continued with a sleep speed of 0 (every grain awake, as the
// sleeping benchmark compares the two): the sleepers start from rest.
TEST(Waking, SleepersRestoredAwakeStartFromRest) {
  for (const auto* name : test::all_integrators) {
    SCOPED_TRACE(name);
    auto c = column(name);
    auto run = make_runner(c);
    test::run_for(*run, 0.039);  // A and B asleep, C falling
    params_of<Sleeping>(c).sleep_speed_m_s = 0;
    auto awake = make_runner(c);
    awake->restore(run->checkpoint());
    EXPECT_EQ(check_first_steps(*awake), 2);
  }
}

// The first 12 drops of studies/scenes/pile_small.toml with sleeping settle with Verlet in
// the times Gear-6 takes (0.40 s on average for both); before the fix drop 12 hit its cap.
TEST(Waking, AVerletPileWithSleepingSettlesLikeGear6) {
  double mean_settle_s[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    auto c = test::composite_scene(effect_gravity | effect_platform | effect_sleeping,
                                   i == 0 ? "gear6" : "verlet");
    c.drop.grains = 12;
    auto run = make_runner(c);
    for (int k = 1; k <= 12; ++k) {
      const auto ev = run->drop_one();
      EXPECT_TRUE(ev.settled) << c.integrator.name() << ", drop " << k;
      mean_settle_s[i] += ev.settle_time_s / 12;
    }
  }
  EXPECT_NEAR(mean_settle_s[1], mean_settle_s[0], 0.1 * mean_settle_s[0]);
}

}  // namespace
}  // namespace sandpile
