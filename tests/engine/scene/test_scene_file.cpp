// Scene files: what is accepted, and that every mistake names the file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_file.hpp"

namespace sandpile {
namespace {

const char* const good_pile = R"(
[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform"]
integrator = "gear5"
seed = 42
[grain]
L = 2e-3
L_over_r = 6
spread = 0.2
[drop]
grains = 7
v_rest = 1e-3
)";

std::string error_of(const std::string& text) {
  try {
    make_runner(parse_scene_text(text, "bad.toml"));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneFile, ReadsEveryDocumentedSection) {
  const auto c = parse_scene_text(good_pile, "good.toml");
  EXPECT_EQ(c.model, GrainModel::composite);
  EXPECT_EQ(c.effects, unsigned{effect_gravity | effect_springs | effect_platform});
  EXPECT_EQ(c.integrator.translation_values, 5);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.grain.size_m, 2e-3);
  EXPECT_DOUBLE_EQ(c.grain.l_over_r, 6);
  EXPECT_DOUBLE_EQ(c.grain.relative_spread, 0.2);
  EXPECT_EQ(c.drop.grains, 7);
  EXPECT_DOUBLE_EQ(c.drop.v_rest_m_s, 1e-3);
}

TEST(SceneFile, UnknownKeyIsNamedWithItsLine) {
  const auto msg = error_of(std::string(good_pile) + "[material]\nYoung = 3\n");
  EXPECT_NE(msg.find("bad.toml:15"), std::string::npos) << msg;
  EXPECT_NE(msg.find("material.Young"), std::string::npos) << msg;
}

TEST(SceneFile, WrongTypeAndOutOfRangeValuesAreRefused) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string s = good_pile;
    s.replace(s.find(from), from.size(), to);
    return error_of(s);
  };
  EXPECT_NE(with("L_over_r = 6", "L_over_r = 1.5").find("grain.L_over_r"), std::string::npos);
  EXPECT_NE(with("L_over_r = 6", "L_over_r = 1.5").find("≥ 2"), std::string::npos);
  EXPECT_NE(with("grains = 7", "grains = \"7\"").find("an integer"), std::string::npos);
  EXPECT_NE(with("L = 2e-3", "L = -2e-3").find("grain.L"), std::string::npos);
  EXPECT_NE(with("integrator = \"gear5\"", "integrator = \"rk4\"").find("scene.integrator"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(good_pile) + "[material]\nmu = -0.1\n").find("material.mu"),
            std::string::npos);
  EXPECT_NE(with("[scene]", "[scene\n").find("TOML syntax error"), std::string::npos);
  // A support fraction of 1 could never be met by a resting grain with nothing on it.
  EXPECT_NE(error_of(std::string(good_pile) + "[sleep]\nsupport = 1\n").find("sleep.support"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(good_pile) + "[sleep]\nwake_all_every = -1\n")
                .find("sleep.wake_all_every"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(good_pile) + "[sleep]\nwake_all_every = 1.5\n").find("an integer"),
            std::string::npos);
  const SceneConfig every_third =
      parse_scene_text(std::string(good_pile) + "[sleep]\nwake_all_every = 3\n", "g.toml");
  EXPECT_EQ(params_of<Sleeping>(every_third).wake_all_every, 3);
  EXPECT_NE(error_of(std::string(good_pile) + "[sleep]\nrefresh_time = -0.01\n")
                .find("sleep.refresh_time"),
            std::string::npos);
  const SceneConfig refreshed =
      parse_scene_text(std::string(good_pile) + "[sleep]\nrefresh_time = 0.05\n", "g.toml");
  EXPECT_EQ(params_of<Sleeping>(refreshed).refresh_time_s, 0.05);
}

TEST(SceneFile, ImpossibleCombinationsAreRefused) {
  EXPECT_NE(error_of("[scene]\nmodel = \"disk\"\neffects = [\"contact\", "
                     "\"springs\"]\n[[body]]\nkind = \"disk\"\n"
                     "x = [0, 0]\nr = 1e-3\n[run]\nuntil = 1e-3\n")
                .find("springs belong to composite grains"),
            std::string::npos);
  EXPECT_NE(error_of("[scene]\nmodel = \"disk\"\neffects = [\"gravity\", \"contact\", "
                     "\"platform\", \"removal\"]\n"
                     "[drop]\ngrains = 3\n")
                .find("platform.kind"),
            std::string::npos);
  EXPECT_NE(error_of("[scene]\nmodel = \"disk\"\neffects = [\"gravity\", \"contact\", "
                     "\"removal\"]\n[drop]\ngrains = 3\n")
                .find("removal needs a finite platform"),
            std::string::npos);
}

TEST(SceneFile, ZeroGrainsIsNamedAtItsLineNotAsAMissingRunSection) {
  std::string text = good_pile;
  text.replace(text.find("grains = 7"), 10, "grains = 0");
  const auto msg = error_of(text);
  // good_pile starts with a newline: [drop] is on line 11, grains on 12.
  EXPECT_NE(msg.find("bad.toml:12: key 'drop.grains'"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("run.until"), std::string::npos) << msg;
}

TEST(SceneFile, AStepAboveTheStabilityBoundIsRefusedNamingTheBound) {
  const auto msg = error_of(
      std::string(good_pile).replace(std::string(good_pile).find("seed"), 4, "dt = 1e-4\nseed"));
  EXPECT_NE(msg.find("scene.dt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stability bound of gear5"), std::string::npos) << msg;
}

TEST(SceneFile, MissingFileIsReported) {
  try {
    parse_scene_file("/nonexistent/scene.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace sandpile
