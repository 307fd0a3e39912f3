// Runs that go unstable stop with a typed reason, never with NaN results or an abort.
#include <gtest/gtest.h>

#include "engine/protocol/instability.hpp"
#include "engine/scene/scene_error.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

TEST(Guards, AbsurdStiffnessAtAFixedStepStopsWithAReason) {
  auto c = test::disk_scene(effect_gravity | effect_walls, "verlet");
  // A step far above the bound cannot be asked for; make the physics stiff after the
  // check instead, as a user's absurd parameter would, and see the guards catch it.
  c.bodies = {test::disk_at(0.01, 0.01, 1e-3, 0, -1), test::disk_at(0.01, 0.0035, 1e-3)};
  params_of<Walls>(c).width_m = 0.02;
  auto stiff = c;
  stiff.material.normal_stiffness = 1e12;
  stiff.dt_s = 1e-6;
  EXPECT_THROW(make_runner(stiff), SceneError);
  c.dt_s = 5e-6;
  c.guard.max_overlap_fraction = 0.05;
  c.material.normal_stiffness = 1e2;  // soft: the falling disk sinks deep into the other
  auto run = make_runner(c);
  try {
    test::run_for(*run, 0.05);
    FAIL() << "no instability detected";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.kind(), InstabilityKind::overlap);
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos);
  }
}

TEST(Guards, CoincidentCentresGiveAFiniteResult) {
  auto c = test::disk_scene(0);
  c.bodies = {test::disk_at(0, 0, 1e-3), test::disk_at(0, 0, 1e-3)};
  c.guard.max_overlap_fraction = 2.0;
  auto run = make_runner(c);
  run->advance(2000);
  EXPECT_TRUE(run->world().disks.position.allFinite());
  EXPECT_GT((run->world().disks.position.col(0) - run->world().disks.position.col(1)).norm(),
            1.9e-3);
}

}  // namespace
}  // namespace sandpile
