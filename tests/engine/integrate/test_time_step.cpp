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

TEST(TimeStep, TheSpinOfADiskWithFourContactsWasUnstableAtThePairsStep) {
  // The step the pair's slide-roll mode alone allowed (0.8 of its bound) is beyond the bound of
  // a disk spinning against four contacts (2·4·γ_s): its friction overshoots every step.
  const auto gear = IntegratorChoice::parse("gear6", 4);
  const double pair_step =
      0.8 * stability_bound(gear, PairKind{"t", 0, 3e4, 1, PairKind::Mode::tangential});
  auto spin = [](int contacts) {
    return PairKind{"spin", 0, 2 * contacts * 3e4, 1, PairKind::Mode::spin, true};
  };
  EXPECT_LT(amplification_radius(gear, spin(3), pair_step), 1.0);
  EXPECT_GT(amplification_radius(gear, spin(4), pair_step), 1.0);
  // The round-grain step now is stable for seven.
  auto c = test::disk_scene(effect_gravity | effect_platform | effect_friction);
  c.drop.grains = 5;
  const double dt = make_runner(c)->dt();
  EXPECT_LE(amplification_radius(gear, spin(7), dt), 1.0 + 1e-9);
  EXPECT_LT(dt, pair_step / 2);
}

TEST(Rotation, SpinInAColumnSqueezedBetweenWallsDecaysAtTheDefaultStep) {
  // Loaded disks in a packing, as a column of five disks that the side walls squeeze with 50 of
  // their weights: each has four contacts. At the step the pair alone allowed (2.72e-6 s) the
  // bottom disk's friction reverses every step and the Coulomb cap holds it in a two-step
  // cycle at 5 mm/s of rim speed for ever, as the disks that kept large round piles from
  // coming to rest (studies/paper/why/README.md); at the default step it stops.
  auto c = test::disk_scene(effect_gravity | effect_friction | effect_walls);
  const double r = 3e-3;
  const double m = disk_mass(r, c.material.density);
  const double sink = m * c.material.gravity / c.material.normal_stiffness;
  const double squeeze = 50 * sink;
  params_of<Walls>(c).width_m = 2 * (r - squeeze);
  for (int k = 0; k < 5; ++k)
    c.bodies.push_back(
        test::disk_at(r - squeeze, r - sink + k * 2 * (r - sink), r, 0, 0, k == 0 ? 10.0 : 0.0));
  auto run = make_runner(c);
  test::run_for(*run, 0.05);
  const auto& d = run->world().disks;
  for (std::int32_t k = 0; k < d.size(); ++k) {
    EXPECT_LT(std::abs(run->spins()->omega[k]) * r, 1e-7) << k;
    EXPECT_LT(d.velocity.col(k).norm(), 1e-7) << k;
  }
}

}  // namespace
}  // namespace sandpile
