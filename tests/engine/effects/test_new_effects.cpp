// Two effects that exist only here, to show what adding one takes: a wall law with a parameter
// of its own (a ceiling at a height read from its [ceiling] table) and an effect with state of
// its own (a step tally, checkpointed). Each is a type with the hooks it uses
// (engine/effects/effect.hpp); the simulation calls those and nothing else, and the scene holds
// the ceiling's parameters under its name without a member of SceneConfig. In the engine an
// effect also takes one line in engine/effects/effect_list.hpp, which gives it its scene-file
// name and has parse_scene read its table; here the scenes are spelled out as Scene<...> types
// and the table is read by the same reader, read_effect_table.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "engine/effects/gravity.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/protocol/simulation.hpp"
#include "engine/scene/scene_file.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// A flat elastic ceiling at y = height: F_y = −Y ξ on a disk that reaches above it.
struct Ceiling {
  static constexpr std::string_view name = "ceiling";

  struct Params {
    double height_m = 0.01;
  };
  static constexpr std::string_view table = "ceiling";
  template <class Table>
  static void read(Table& t, Params& p) {
    if (auto h = t.number("height", 0, std::numeric_limits<double>::infinity(), true))
      p.height_m = *h;
  }

  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    auto& d = ctx.world.disks;
    const double height_m = params_of<Ceiling>(ctx.config).height_m;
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

// The rising disk's scene with the ceiling's own table read from a scene file's text.
SceneConfig rising_disk_under(const std::string& ceiling_table) {
  auto c = rising_disk();
  const toml::table root = toml::parse(ceiling_table);
  TableReader top(root, "", "ceiling.toml");
  read_effect_table<Ceiling>(top, "ceiling.toml", c);
  top.finish();
  return c;
}

TEST(NewEffects, ACeilingReadsItsHeightFromItsOwnTable) {
  // At 0.5 m/s for 0.05 s the disk's top rises from 1 mm to 26 mm: under a ceiling at 3 cm it
  // never arrives, under one at 2 cm it comes back down.
  const auto high = rising_disk_under("[ceiling]\nheight = 0.03\n");
  const auto low = rising_disk_under("[ceiling]\nheight = 0.02\n");
  EXPECT_DOUBLE_EQ(params_of<Ceiling>(high).height_m, 0.03);
  Simulation<Scene<NormalContact, Ceiling>> above(high), below(low);
  test::run_for(above, 0.05);
  test::run_for(below, 0.05);
  EXPECT_DOUBLE_EQ(above.world().disks.velocity(1, 0), 0.5);
  EXPECT_NEAR(below.world().disks.velocity(1, 0), -0.5, 0.005);
}

TEST(NewEffects, ACeilingTableIsCheckedLikeEveryOther) {
  auto error_of = [](const std::string& text) {
    try {
      rising_disk_under(text);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("[ceiling]\nheight = -1\n").find("ceiling.height"), std::string::npos);
  EXPECT_NE(error_of("[ceiling]\nhieght = 0.02\n").find("ceiling.hieght"), std::string::npos);
  EXPECT_EQ(error_of("[ceiling]\nheight = 0.02\n"), "");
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
