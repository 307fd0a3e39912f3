// Conservation laws: momentum in free collisions, orbital plus spin angular momentum with
// friction (to the order of overlap/radius, SPEC 2.3), energy without damping, and the
// classical end of a disk sliding on a frictional floor: rolling at 2/3 of its speed.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/state/rng.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// A cloud of disks on a jittered lattice with random velocities, bound to collide.
std::vector<BodySpec> gas(int n, std::uint64_t seed, bool spins) {
  Rng rng(seed, RngStream::bodies);
  std::vector<BodySpec> out;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int k = 0; k < n; ++k) {
    const double r = rng.uniform(1e-3, 2e-3);
    out.push_back(test::disk_at(4.5e-3 * (k % side) + rng.uniform(-2e-4, 2e-4), 4.5e-3 * (k / side),
                                r, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                                spins ? rng.uniform(-50, 50) : 0));
  }
  return out;
}

Eigen::Vector2d momentum(const World& w) {
  return w.disks.velocity * w.disks.mass.matrix();
}

double angular_momentum(const Runner& r) {
  const auto& d = r.world().disks;
  double l = 0;
  for (std::int32_t k = 0; k < d.size(); ++k)
    l += d.mass[k] * (d.position(0, k) * d.velocity(1, k) - d.position(1, k) * d.velocity(0, k));
  if (const auto* s = r.spins()) l += (s->omega / s->inv_inertia).sum();
  return l;
}

class EveryIntegrator : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryIntegrator, FreeCollisionsConserveMomentum) {
  auto c = test::disk_scene(effect_friction, GetParam());
  c.bodies = gas(64, 11, true);
  auto run = make_runner(c);
  const Eigen::Vector2d p0 = momentum(run->world());
  const double scale =
      (run->world().disks.velocity.colwise().norm().array() * run->world().disks.mass.transpose())
          .sum();
  test::run_for(*run, 0.05);
  EXPECT_LT((momentum(run->world()) - p0).norm(), 1e-12 * scale);
}

TEST_P(EveryIntegrator, FrictionConservesOrbitalPlusSpinAngularMomentum) {
  auto c = test::disk_scene(effect_friction, GetParam());
  c.bodies = gas(64, 12, true);
  auto run = make_runner(c);
  const double l0 = angular_momentum(*run);
  double scale = 0;  // Σ |m x × v| + |I ω|: the size of the terms that must cancel
  const auto& d0 = run->world().disks;
  for (std::int32_t k = 0; k < d0.size(); ++k)
    scale += d0.mass[k] * d0.position.col(k).norm() * d0.velocity.col(k).norm();
  test::run_for(*run, 0.05);
  // The lever arms are the radii, r_i + r_j > d during contact: the error is of the order
  // of the overlap over the radius (here below 1 %) times the torque impulses.
  EXPECT_LT(std::abs(angular_momentum(*run) - l0), 5e-3 * scale);
}

TEST_P(EveryIntegrator, WithoutDampingEnergyStaysWithinABoundOverOneHundredThousandSteps) {
  auto c = test::disk_scene(effect_walls, GetParam());
  c.material.normal_damping = 0;
  params_of<Walls>(c).width_m = 0.04;
  c.bodies = gas(36, 13, false);
  for (auto& b : c.bodies) b.position += Eigen::Vector2d{3e-3, 3e-3};
  auto run = make_runner(c);
  const double e0 = run->kinetic_energy() + run->potential_energy();
  double worst = 0;
  for (int block = 0; block < 100; ++block) {
    run->advance(1000);
    worst = std::max(worst, std::abs(run->kinetic_energy() + run->potential_energy() - e0) / e0);
  }
  EXPECT_EQ(run->steps(), 100000);
  // Measured at the default step (t_c/20), largest relative deviation over 1e5 steps:
  // gear3 4.3e-4, gear4 1.1e-3, gear5 1.1e-4, gear6 3.0e-4, verlet 4.3e-4.
  EXPECT_LT(worst, 2e-3) << GetParam();
  RecordProperty("relative_energy_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Integrators, EveryIntegrator, ::testing::ValuesIn(test::all_integrators));

TEST(Rolling, DiskSlidingOnAFrictionalFloorEndsRollingAtTwoThirdsOfItsSpeed) {
  auto c = test::disk_scene(effect_gravity | effect_friction | effect_walls);
  params_of<Walls>(c).width_m = 1.0;
  const double r = 3e-3, v0 = 0.2;
  const double m = disk_mass(r, c.material.density);
  // Start at rest on the floor at the static overlap m g / Y.
  c.bodies = {test::disk_at(0.1, r - m * c.material.gravity / c.material.normal_stiffness, r, v0)};
  auto run = make_runner(c);
  test::run_for(*run, 0.1);
  const double v = run->world().disks.velocity(0, 0);
  const double omega = run->spins()->omega[0];
  EXPECT_NEAR(v, 2.0 / 3.0 * v0, 0.005 * v0);
  // Rolling to +x turns clockwise: ω r = −v when the contact point is at rest.
  EXPECT_NEAR(omega * r, -v, 1e-4 * v0);
}

TEST(Rotation, FrictionlessScenesHoldNoSpinState) {
  auto c = test::disk_scene(effect_gravity | effect_walls);
  c.bodies = {test::disk_at(0.01, 0.01, 1e-3)};
  EXPECT_EQ(make_runner(c)->spins(), nullptr);
  c.effects |= effect_friction;
  EXPECT_NE(make_runner(c)->spins(), nullptr);
}

}  // namespace
}  // namespace sandpile
