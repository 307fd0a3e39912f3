// The five-disk grain (Eq. 1, 5, 6): built at rest it is force-free; dropped on the platform
// it comes to rest; with friction its disks spin.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/effects/grain_springs.hpp"
#include "engine/state/byte_codec.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

TEST(CompositeGrain, BuiltWithEightSpringsAndATouchingCentreDisk) {
  World w;
  add_composite_grain(w, {{0, 0}, 3e-3, 0.75e-3, 0.3, {0, 0}, 0}, 2.65);
  ASSERT_EQ(w.disks.size(), 5);
  ASSERT_EQ(w.springs.size(), 8u);
  const double rm = w.disks.radius[4];
  EXPECT_NEAR(rm, 3e-3 / std::sqrt(2.0) - 0.75e-3, 1e-15);  // Eq. 1
  for (std::size_t s = 0; s < 8; ++s) {
    const double d =
        (w.disks.position.col(w.springs.first[s]) - w.disks.position.col(w.springs.second[s]))
            .norm();
    EXPECT_NEAR(d, w.springs.rest_length[s], 1e-15);
  }
  // Spokes just touch: corner radius + centre radius = L/√2.
  EXPECT_NEAR((w.disks.position.col(0) - w.disks.position.col(4)).norm(), 0.75e-3 + rm, 1e-15);
}

// GrainSprings keeps a grain's five disk forces in registers for the builder's order of its
// eight springs and does not check that order at every step: built, thinned out and reloaded
// from a checkpoint, every grain of eight springs must still have it.
TEST(CompositeGrain, EveryGrainKeepsTheBuildersSpringLayout) {
  World w;
  for (int k = 0; k < 6; ++k)
    add_composite_grain(w, {{0.01 * k, 0.01}, 3e-3, 3e-3 / (2 + k), 0.4 * k, {0, 0}, 0}, 2.65);
  add_round_grain(w, {0.1, 0.01}, 1e-3, 2.65);
  const auto laid_out = [](const World& world) {
    int grains = 0;
    for (const auto& g : world.grains)
      if (g.spring_count == 8) {
        EXPECT_TRUE(GrainSprings::builder_layout(world.springs, g));
        ++grains;
      }
    return grains;
  };
  EXPECT_EQ(laid_out(w), 6);
  std::vector<bool> gone(w.grains.size(), false);
  gone[0] = gone[3] = true;
  w.remove_grains(gone);
  EXPECT_EQ(laid_out(w), 4);
  ByteWriter out;
  w.save(out);
  const auto bytes = out.take();
  World back;
  ByteReader in(bytes);
  back.load(in);
  EXPECT_EQ(laid_out(back), 4);
  // A spring order the step would get wrong is told apart.
  std::swap(back.springs.first[back.grains[1].first_spring + 5],
            back.springs.second[back.grains[1].first_spring + 5]);
  EXPECT_FALSE(GrainSprings::builder_layout(back.springs, back.grains[1]));
}

TEST(CompositeGrain, AtRestIsForceFree) {
  for (double a : {2.0, 4.0, 9.657, 50.0}) {
    auto c = test::composite_scene(0);
    c.bodies = {test::grain_at(0, 0, 3e-3, a, 0.7)};
    auto run = make_runner(c);
    run->advance(20000);
    const auto& d = run->world().disks;
    EXPECT_LT(d.velocity.cwiseAbs().maxCoeff(), 1e-12) << "L/r = " << a;
    EXPECT_LT((d.position.col(0) - Eigen::Vector2d(0, 0)).norm(), 3e-3) << "L/r = " << a;
  }
}

TEST(CompositeGrain, DroppedOnThePlatformComesToRest) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.drop.grains = 1;
  auto run = make_runner(c);
  const auto ev = run->drop_one();
  EXPECT_TRUE(ev.settled);
  EXPECT_LT(ev.settle_time_s, 0.5);
  const auto& d = run->world().disks;
  EXPECT_LT(d.velocity.colwise().norm().maxCoeff(), c.drop.v_rest_m_s);
  // It rests on the platform: above the line of platform centres, below the drop height.
  EXPECT_GT(d.position.row(1).minCoeff(), 0.0);
  EXPECT_LT(d.position.row(1).maxCoeff(), 0.02);
}

TEST(CompositeGrain, FrictionGivesItsDisksSpin) {
  auto c = test::composite_scene(effect_gravity | effect_platform | effect_friction);
  c.bodies = {test::grain_at(0, 8e-3, 3e-3, 4, 0.3)};
  auto run = make_runner(c);
  ASSERT_NE(run->spins(), nullptr);
  test::run_for(*run, 0.05);
  EXPECT_GT(run->spins()->omega.abs().maxCoeff(), 1.0);  // rad/s, from landing on a corner
}

}  // namespace
}  // namespace sandpile
