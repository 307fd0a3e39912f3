// Hard cases that must stay numerically stable (issue 6, part 3): extreme shapes and mass
// ratios, fast impacts, deep static loads, spawned overlaps, size extremes, steps near the
// bound, and runs capped before they settle. Each asserts finiteness, bounded energy and the
// physically expected outcome.
#include <gtest/gtest.h>

#include <cmath>

#include "../engine/scene_fixtures.hpp"
#include "engine/integrate/time_step.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "engine/scene/scene_error.hpp"

namespace sandpile {
namespace {

double total_energy(Runner& r) {
  return r.kinetic_energy() + r.potential_energy();
}

// One composite grain dropped onto the platform by the drop protocol: it stays whole, its
// energy falls, and it comes to rest.
// Near-round grains (large L/r) on the frictionless platform slide rather than lock, so they
// are only required to stay whole, lose energy and stay above the platform.
void drop_one_grain(double l_over_r, double density, bool must_settle = true) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.material.density = density;
  c.grain.l_over_r = l_over_r;
  c.drop.grains = 1;
  c.drop.max_time_s = 3;
  auto run = make_runner(c);
  const auto ev = run->drop_one();
  const auto& d = run->world().disks;
  ASSERT_TRUE(d.position.allFinite()) << "L/r = " << l_over_r;
  if (must_settle) {
    EXPECT_TRUE(ev.settled) << "L/r = " << l_over_r;
  }
  // Energy only leaves: what moves at the end is less than the fall released.
  const double released = run->world().grains[0].mass_kg * c.material.gravity * c.drop.height_m;
  EXPECT_LT(run->kinetic_energy(), released) << "L/r = " << l_over_r;
  EXPECT_GT(d.position.row(1).minCoeff(), 0.0) << "L/r = " << l_over_r;
  // Still one grain: every spring near its rest length.
  const auto& s = run->world().springs;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double len = (d.position.col(s.first[k]) - d.position.col(s.second[k])).norm();
    EXPECT_NEAR(len, s.rest_length[k], 0.05 * s.rest_length[k]) << "L/r = " << l_over_r;
  }
}

TEST(HardCases, CornerDisksTouchingAtLOverRTwoAndJustAbove) {
  drop_one_grain(2.0, 2.65);
  drop_one_grain(2.0001, 2.65);
}

TEST(HardCases, TinyCornersOnALargeCentreAtLOverRFifty) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.bodies = {test::grain_at(0, 0.01, 3e-3, 50)};
  // The automatic step follows the light corner disks (mass ratio ~ 2000 to the centre).
  std::string which;
  const double bound = stability_bound(c.integrator, pair_kinds(c), &which);
  EXPECT_LE(make_runner(c)->dt(), bound);
  drop_one_grain(50, 2.65, false);
}

TEST(HardCases, ConstantGrainMassRuleFromLOverRTwoToFifty) {
  // ρ(a) = ρ0·A(4)/A(a) keeps the grain mass of L/r = 4 (SPEC 8.4).
  auto area = [](double a) {
    const double L = 3e-3, r = L / a, rm = L / std::sqrt(2.0) - r;
    return M_PI * (4 * r * r + rm * rm);
  };
  for (double a : {2.0, 3.0, 6.0, 9.657, 20.0, 50.0})
    drop_one_grain(a, 2.65 * area(4) / area(a), a <= 6);
}

TEST(HardCases, AGrainHittingThePileAtFiveMetresPerSecond) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  // A little heap: a row of five grains on the platform and two on top, then one at 5 m/s.
  for (int k = 0; k < 5; ++k)
    c.bodies.push_back(test::grain_at(-9e-3 + 4.5e-3 * k, 5.8e-3, 2.9e-3, 4));
  c.bodies.push_back(test::grain_at(-2.25e-3, 10.4e-3, 2.9e-3, 4));
  c.bodies.push_back(test::grain_at(2.25e-3, 10.4e-3, 2.9e-3, 4));
  auto fast = test::grain_at(0, 18e-3, 3e-3, 4, 0.3);
  fast.velocity = {0, -5};
  c.bodies.push_back(fast);
  auto run = make_runner(c);
  const double e0 = total_energy(*run);
  test::run_for(*run, 0.3);
  const auto& d = run->world().disks;
  ASSERT_TRUE(d.position.allFinite());
  EXPECT_LT(total_energy(*run), e0);
  EXPECT_GT(d.position.row(1).minCoeff(), 0.0);  // nothing tunnelled through the platform
}

TEST(HardCases, ThousandDiskColumnAtRestCarriesItsWeightToTheBottom) {
  auto c = test::disk_scene(effect_gravity | effect_walls);
  const double r = 1e-3, y = c.material.normal_stiffness, g = c.material.gravity;
  const double m = disk_mass(r, c.material.density);
  const int n = 1000;
  params_of<Walls>(c).width_m = 2 * r * 1.001;
  // Built at its static equilibrium: the contact under disk k carries the n − k disks above.
  double centre = r - n * m * g / y;
  for (int k = 0; k < n; ++k) {
    c.bodies.push_back(test::disk_at(r * 1.0005, centre, r));
    centre += 2 * r - (n - k - 1) * m * g / y;
  }
  auto run = make_runner(c);
  test::run_for(*run, 0.1);  // about 800 contact times of a pair
  const auto& d = run->world().disks;
  ASSERT_TRUE(d.position.allFinite());
  EXPECT_LT(d.velocity.cwiseAbs().maxCoeff(), 1e-4);  // m/s: still at rest
  // The bottom overlap holds the whole column, Y ξ = N m g, and the loads shrink upwards.
  const double floor_overlap = r - d.position(1, 0);
  EXPECT_NEAR(y * floor_overlap, n * m * g, 0.01 * n * m * g);
  const double low = 2 * r - (d.position(1, 1) - d.position(1, 0));
  const double high = 2 * r - (d.position(1, n - 1) - d.position(1, n - 2));
  EXPECT_NEAR(y * low, (n - 1) * m * g, 0.01 * n * m * g);
  EXPECT_LT(high, low / 100);
  EXPECT_LT(floor_overlap, c.guard.max_overlap_fraction * r);
}

TEST(HardCases, GrainsSpawnedOverlappingSeparateWithAFiniteResult) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.bodies = {test::grain_at(0, 0.01, 3e-3, 4, 0.0), test::grain_at(0.5e-3, 0.0102, 3e-3, 4, 0.4)};
  c.guard.max_overlap_fraction = 2.0;
  auto run = make_runner(c);
  test::run_for(*run, 0.3);
  EXPECT_TRUE(run->world().disks.position.allFinite());
  EXPECT_TRUE(run->world().disks.velocity.allFinite());
}

TEST(HardCases, MonodisperseAndWideSpreadPiles) {
  for (double spread : {0.0, 0.4}) {
    auto c = test::composite_scene(effect_gravity | effect_platform | effect_sleeping);
    c.grain.relative_spread = spread;
    c.drop.grains = 5;
    auto run = make_runner(c);
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(run->drop_one().settled) << spread;
    EXPECT_TRUE(run->world().disks.position.allFinite());
    EXPECT_GT(run->world().disks.radius.minCoeff(), 0.0);
  }
}

TEST(HardCases, StepJustBelowTheBoundStaysBoundedForAMillionStepsWithoutDamping) {
  for (const char* integ : {"gear6", "verlet"}) {
    auto c = test::disk_scene(effect_gravity | effect_walls, integ);
    c.material.normal_damping = 0;
    params_of<Walls>(c).width_m = 0.01;
    c.bodies = {test::disk_at(0.005, 0.004, 1.5e-3)};
    std::string which;
    c.dt_s = 0.98 * stability_bound(c.integrator, pair_kinds(c), &which);
    auto run = make_runner(c);
    const double e0 = total_energy(*run);
    // So close to the bound the step is coarse and the energy swings (Verlet ±60 %), but it
    // must not grow: the swings of the last tenth are no larger than those of the first.
    double early = 0, late = 0;
    for (int k = 0; k < 100; ++k) {
      run->advance(10000);
      const double err = std::abs(total_energy(*run) - e0) / e0;
      ASSERT_TRUE(std::isfinite(err));
      (k < 10 ? early : late) = std::max(k < 10 ? early : late, err);
    }
    EXPECT_EQ(run->steps(), 1000000);
    EXPECT_LT(late, 1.5 * early + 0.05) << integ;
    c.dt_s = 1.05 * *c.dt_s / 0.98;
    EXPECT_THROW(make_runner(c), SceneError) << integ;
  }
}

TEST(HardCases, RoundGrainsThatDoNotComeToRestHonourTheTimeCap) {
  auto c = test::disk_scene(effect_gravity | effect_friction | effect_platform);
  c.drop.grains = 3;
  c.drop.max_time_s = 0.02;  // shorter than the fall: no drop can settle
  auto run = make_runner(c);
  for (int k = 0; k < 3; ++k) {
    const auto ev = run->drop_one();
    EXPECT_FALSE(ev.settled);
    EXPECT_NEAR(ev.settle_time_s, 0.02, 2 * c.drop.check_interval_s);
  }
}

}  // namespace
}  // namespace sandpile
