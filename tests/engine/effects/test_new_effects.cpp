// Two effects that exist only here, to show what adding one takes: a wall law (a ceiling) and
// an effect with state of its own (a step tally, checkpointed). Each is a type with the hooks
// it uses (engine/effects/effect.hpp); the simulation calls those and nothing else. In the
// engine an effect also takes one line in engine/effects/effect_list.hpp, which gives it its
// scene-file name; here the scenes are spelled out as Scene<...> types instead.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "engine/effects/gravity.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/protocol/simulation.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// A flat elastic ceiling at y = height: F_y = −Y ξ on a disk that reaches above it.
struct Ceiling {
  static constexpr std::string_view name = "ceiling";
  static constexpr double height_m = 0.01;

  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    auto& d = ctx.world.disks;
    for_each_disk(ctx.disks, [&](std::int32_t k) {
      const double xi = d.position(1, k) + d.radius[k] - height_m;
      if (xi > 0) d.force(1, k) -= ctx.config.material.normal_stiffness * xi;
    });
  }
};

// Counts the steps taken; the count is part of the checkpoint.
struct StepTally {
  static constexpr std::string_view name = "tally";
  struct State {
    std::int64_t steps = 0;
  };
  template <class Stage>
  static void after_step(State& s, Stage&) {
    ++s.steps;
  }
  template <class St, class Archive>
  static void describe(St& s, Archive& a) {
    a.value(s.steps);
  }
};

SceneConfig rising_disk() {
  auto c = test::disk_scene(0);
  c.bodies = {test::disk_at(0, 0, 1e-3, 0, 0.5)};
  return c;
}

TEST(NewEffects, ACeilingSendsARisingDiskBackDownAtTheSpeedItCameWith) {
  Simulation<Scene<NormalContact, Ceiling>> with(rising_disk());
  Simulation<Scene<NormalContact>> without(rising_disk());
  test::run_for(with, 0.05);
  test::run_for(without, 0.05);
  EXPECT_NEAR(with.world().disks.velocity(1, 0), -0.5, 0.005);
  EXPECT_DOUBLE_EQ(without.world().disks.velocity(1, 0), 0.5);
}

TEST(NewEffects, AStatefulEffectKeepsItsStateThroughACheckpoint) {
  using S = Scene<NormalContact, StepTally>;
  Simulation<S> first(rising_disk());
  first.advance(25);
  EXPECT_EQ(first.state_of<StepTally>().steps, 25);
  Simulation<S> second(rising_disk());
  second.restore(first.checkpoint());
  EXPECT_EQ(second.state_of<StepTally>().steps, 25);
  second.advance(5);
  EXPECT_EQ(second.state_of<StepTally>().steps, 30);
}

TEST(NewEffects, ACheckpointRefusesASceneWithOtherEffectsAndNamesBoth) {
  Simulation<Scene<NormalContact, StepTally>> tallied(rising_disk());
  Simulation<Scene<NormalContact, Ceiling>> ceiling(rising_disk());
  try {
    ceiling.restore(tallied.checkpoint());
    FAIL() << "restored into another effect set";
  } catch (const std::runtime_error& e) {
    const std::string_view what = e.what();
    EXPECT_NE(what.find("[contact,tally]"), std::string_view::npos) << what;
    EXPECT_NE(what.find("[contact,ceiling]"), std::string_view::npos) << what;
  }
}

}  // namespace
}  // namespace sandpile
