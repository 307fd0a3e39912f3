// How many runs each sweep mode and seed form gives, in which order, with which scenes.
#include <gtest/gtest.h>

#include "study_test_support.hpp"

namespace sandpile::sweep::testing {

TEST(Expansion, GridIsTheCartesianProductWithSeedsInnermost) {
  const auto s = load(inline_study("g", R"(
[sweep]
mode = "grid"
"grain.L_over_r" = [2.5, 4, 9.657]
"drop.grains" = [20, 30]
seeds = [1, 2]
)"));
  ASSERT_EQ(s.runs.size(), 3u * 2u * 2u);
  // Axes in key order, the first outermost: drop.grains before grain.L_over_r.
  EXPECT_EQ(s.runs[0].label, "drop.grains=20 grain.L_over_r=2.5 seed=1");
  EXPECT_EQ(s.runs[1].label, "drop.grains=20 grain.L_over_r=2.5 seed=2");
  EXPECT_EQ(s.runs[2].label, "drop.grains=20 grain.L_over_r=4 seed=1");
  EXPECT_EQ(s.runs[11].label, "drop.grains=30 grain.L_over_r=9.657 seed=2");
  EXPECT_EQ(s.runs[11].scene.drop.grains, 30);
  EXPECT_DOUBLE_EQ(s.runs[11].scene.grain.l_over_r, 9.657);
  EXPECT_EQ(s.runs[11].scene.seed, 2u);
}

TEST(Expansion, ZipPairsTheAxesElementByElement) {
  const auto s = load(inline_study("z", R"(
[sweep]
mode = "zip"
"grain.L_over_r" = [2.5, 4, 16]
"drop.grains" = [20, 30, 40]
seeds = { count = 2 }
)"));
  ASSERT_EQ(s.runs.size(), 3u * 2u);
  EXPECT_EQ(s.runs[4].label, "drop.grains=40 grain.L_over_r=16 seed=1");
  EXPECT_EQ(s.runs[4].scene.drop.grains, 40);
  EXPECT_DOUBLE_EQ(s.runs[4].scene.grain.l_over_r, 16);
}

TEST(Expansion, ListRunsEachExplicitSet) {
  const auto s = load(inline_study("l", R"(
[sweep]
mode = "list"
seeds = [7]
[[sweep.set]]
"grain.L_over_r" = 2.5
[[sweep.set]]
"grain.L_over_r" = 16
"scene.integrator" = "gear4"
[[sweep.set]]
drop.grains = 25
)"));
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.runs[1].label, "grain.L_over_r=16 scene.integrator=gear4 seed=7");
  EXPECT_EQ(s.runs[1].scene.integrator.name(), IntegratorChoice::parse("gear4", 4).name());
  EXPECT_EQ(s.runs[2].scene.drop.grains, 25);
  EXPECT_DOUBLE_EQ(s.runs[2].scene.grain.l_over_r, 4);  // the base value
}

TEST(Expansion, SeedFormsGiveTheSeedsTheySay) {
  const auto listed = load(inline_study("a", "[sweep]\nseeds = [5, 3, 9]\n"));
  ASSERT_EQ(listed.runs.size(), 3u);
  EXPECT_EQ(listed.runs[0].seed, 5u);
  EXPECT_EQ(listed.runs[2].seed, 9u);
  const auto counted = load(inline_study("b", "[sweep]\nseeds = { count = 4, base = 10 }\n"));
  ASSERT_EQ(counted.runs.size(), 4u);
  EXPECT_EQ(counted.runs[0].seed, 10u);
  EXPECT_EQ(counted.runs[3].seed, 13u);
  EXPECT_EQ(counted.runs[3].scene.seed, 13u);
  const auto defaulted = load(inline_study("c", "[sweep]\nseeds = { count = 2 }\n"));
  EXPECT_EQ(defaulted.runs[0].seed, 1u);  // base defaults to 1
}

TEST(Expansion, WithoutSeedsTheSceneSeedIsTheRunSeed) {
  const auto none = load(inline_study("n", ""));
  ASSERT_EQ(none.runs.size(), 1u);
  EXPECT_EQ(none.runs[0].seed, 1u);
  auto text = inline_study("m", "");
  text.replace(text.find("model"), 0, "seed = 42\n");
  const auto own = load(text);
  EXPECT_EQ(own.runs[0].seed, 42u);
  EXPECT_NE(own.runs[0].params_json.find(R"("seed":42)"), std::string::npos);
}

TEST(Expansion, QuotedAndDottedAxisKeysAreTheSame) {
  const auto quoted = load(inline_study("q", "[sweep]\n\"grain.L_over_r\" = [2.5, 4]\n"));
  const auto dotted = load(inline_study("q", "[sweep]\ngrain.L_over_r = [2.5, 4]\n"));
  EXPECT_EQ(ids(quoted), ids(dotted));
}

TEST(Expansion, AnySceneSectionCanBeSwept) {
  const auto s = load(inline_study("s", R"(
[sweep]
"material.gamma" = [1e4, 1.5e4]
"sleep.speed" = [1e-3]
"platform.radius" = [2e-3]
)"));
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.runs[0].scene.material.normal_damping, 1e4);
  EXPECT_DOUBLE_EQ(params_of<Sleeping>(s.runs[0].scene).sleep_speed_m_s, 1e-3);
  EXPECT_DOUBLE_EQ(params_of<PlatformContact>(s.runs[1].scene).mean_radius_m, 2e-3);
}

TEST(Expansion, StudyHeaderKeysAreRead) {
  const auto s = load(R"([study]
name = "h"
checkpoint_every = 7
snapshots = [20, 10]
)" + std::string(base_scene_sections));
  EXPECT_EQ(s.name, "h");
  EXPECT_EQ(s.checkpoint_every, 7);
  EXPECT_EQ(s.snapshot_drops, (std::vector<std::int64_t>{10, 20}));
  EXPECT_EQ(s.path, "mem/study.toml");
  EXPECT_NE(s.text.find("checkpoint_every = 7"), std::string::npos);
}

TEST(Expansion, BaseFileIsReadRelativeToTheStudyAndInlineSectionsOverrideIt) {
  TempDir dir;
  dir.write("scenes/pile.toml", base_scene_sections);
  const auto path = dir.write("studies/s.toml", R"([study]
name = "b"
base = "../scenes/pile.toml"
[drop]
height = 0.01
[sweep]
"grain.L_over_r" = [2.5, 4]
)");
  const auto s = load_study(path);
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].scene.drop.grains, 20);             // from the base file
  EXPECT_DOUBLE_EQ(s.runs[0].scene.drop.height_m, 0.01);  // from the study
  EXPECT_DOUBLE_EQ(s.runs[0].scene.grain.l_over_r, 2.5);
}

TEST(Expansion, SpecFillsTheStoreColumns) {
  const auto s = load(inline_study("p", R"(
[platform]
kind = "finite"
length = 0.5
[sweep]
"grain.L_over_r" = [9.657]
seeds = [3]
)"));
  const auto spec = s.runs.at(0).spec();
  EXPECT_EQ(spec.id, s.runs[0].id);
  EXPECT_EQ(spec.params_json, s.runs[0].params_json);
  EXPECT_EQ(spec.seed, 3);
  EXPECT_EQ(spec.model, "composite");
  EXPECT_DOUBLE_EQ(spec.l_over_r, 9.657);
  EXPECT_EQ(spec.grains, 20);
  EXPECT_DOUBLE_EQ(spec.spread, 0.1);
  ASSERT_TRUE(spec.platform_length_m.has_value());
  EXPECT_DOUBLE_EQ(*spec.platform_length_m, 0.5);
  const auto infinite = load(inline_study("p", "")).runs.at(0).spec();
  EXPECT_FALSE(infinite.platform_length_m.has_value());
}

}  // namespace sandpile::sweep::testing
