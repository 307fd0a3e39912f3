// The automatic step and the stability bounds: the bound computed from the amplification
// matrix is where integration really starts to diverge.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/integrate/time_step.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

TEST(TimeStep, ContactTimeOfTheLinearSpringDashpot) {
  const PairKind k{"c", 1e4, 1.5e4, 2.34e-6};
  const double w0 = std::sqrt(1e4 / 2.34e-6);
  EXPECT_NEAR(k.contact_time(), M_PI / std::sqrt(w0 * w0 - 7500.0 * 7500.0), 1e-15);
}

TEST(TimeStep, LightestPairOfTheScenesSizeLawSetsTheStep) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.drop.grains = 10;
  const auto kinds = pair_kinds(c);
  const auto ts = time_step_from_pairs(kinds, 20);
  // Lightest disk: a corner disk of the smallest grain, L = (1 − 3σ) L̄.
  const double r = 0.7 * 3e-3 / 4;
  const PairKind lightest{"", 1e4, 1.5e4, disk_mass(r, 2.65) / 2};
  EXPECT_NEAR(ts.contact_time_s, lightest.contact_time(), 1e-12 * ts.contact_time_s);
  EXPECT_NEAR(ts.dt_s, ts.contact_time_s / 20, 1e-20);
  EXPECT_EQ(ts.limiting_pair, "disk–disk contact");
}

// Measured: a composite grain landing on the platform gains energy in jumps with gear6 at
// t_c/20 of the lightest pair; the multi-bond grain modes bound the step below that.
TEST(TimeStep, GrainModesBoundTheCompositeStepBelowThePairContactTime) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.bodies = {test::grain_at(5e-4, 12e-3, 3e-3, 4, 0.4)};
  const auto kinds = pair_kinds(c);
  std::string which;
  const double bound = stability_bound(c.integrator, kinds, &which);
  EXPECT_EQ(which, "corner disk of a grain");
  EXPECT_LT(bound, time_step_from_pairs(kinds, 20).dt_s);
  auto fall = make_runner(c);
  EXPECT_LE(fall->dt(), bound);
  // The grain lands, bounces and rolls without its energy ever growing.
  double e = fall->kinetic_energy() + fall->potential_energy();
  for (int k = 0; k < 2000; ++k) {
    fall->advance(100);
    const double now = fall->kinetic_energy() + fall->potential_energy();
    ASSERT_LE(now, e * (1 + 1e-9) + 1e-15) << "energy grew at step " << fall->steps();
    e = now;
  }
}

TEST(TimeStep, VerletBoundOnTheUndampedOscillatorIsTwoOverOmega) {
  IntegratorChoice v = IntegratorChoice::parse("verlet");
  const PairKind k{"u", 1.0, 0.0, 1.0};
  EXPECT_NEAR(stability_bound(v, k), 2.0, 1e-6);
}

// Integrate the scalar test system directly with the production Gear routines.
template <int Q>
double grow(const PairKind& k, double dt, int steps) {
  GearHistory h;
  h.resize(Q, 1);
  double x = 1, v = 0;
  const double w2 = k.stiffness / k.effective_mass;
  for (int s = 0; s < steps; ++s) {
    gear_predict<Q, 1>(&x, &v, h, AllDisks{1}, dt);
    const double a = -w2 * x - k.damping_rate * v;
    gear_correct<Q, 1>(&x, &v, h, AllDisks{1}, dt, [&]<class>(std::size_t) { return a; });
  }
  return std::hypot(x, v * dt);
}

TEST(TimeStep, GearSixDivergesJustAboveItsBoundAndNotJustBelow) {
  const PairKind k{"c", 1e4, 1.5e4, 2.34e-6};
  const double b = stability_bound(IntegratorChoice::parse("gear6"), k);
  EXPECT_LT(grow<6>(k, 0.97 * b, 20000), 1.0);
  EXPECT_GT(grow<6>(k, 1.03 * b, 20000), 1e3);
}

TEST(TimeStep, ViscousFrictionOfRoundGrainsBoundsTheStepOfGearSix) {
  const PairKind t{"t", 0, 3e4, 1, PairKind::Mode::tangential};
  const double gear6_4 = stability_bound(IntegratorChoice::parse("gear6", 4), t);
  const double verlet = stability_bound(IntegratorChoice::parse("verlet"), t);
  // Verlet on ẍ = −c ẋ is stable for c dt < 2/3 · … : here c = 3 γ_s for the slide-roll mode.
  EXPECT_NEAR(verlet, 2.0 / (3 * 3e4), 1e-3 * verlet);
  EXPECT_LT(gear6_4, verlet);
  // The default round-grain step is capped under it rather than refused.
  auto c = test::disk_scene(effect_gravity | effect_platform | effect_friction);
  c.drop.grains = 5;
  auto run = make_runner(c);
  EXPECT_LE(run->dt(), gear6_4);
}

}  // namespace
}  // namespace sandpile
