// Run identity: ids depend on a run's own parameters, seed and the model version, and on
// nothing about the study file that holds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "study_test_support.hpp"
#include "sweep/study/run_identity.hpp"

namespace sandpile::sweep::testing {

namespace {

std::vector<std::string> sorted_ids(const Study& s) {
  auto v = ids(s);
  std::sort(v.begin(), v.end());
  return v;
}

bool contains_all(const std::vector<std::string>& big, const std::vector<std::string>& small) {
  return std::all_of(small.begin(), small.end(), [&](const std::string& id) {
    return std::find(big.begin(), big.end(), id) != big.end();
  });
}

}  // namespace

TEST(RunIds, AreThirtyTwoHexDigits) {
  const auto s = load(inline_study("x", ""));
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].id.size(), 32u);
  EXPECT_EQ(s.runs[0].id.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(s.runs[0].id, run_id(s.runs[0].params_json));
}

TEST(RunIds, ReorderingKeysSectionsAndAxesChangesNothing) {
  const auto a = load(R"([study]
name = "a"
[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform"]
integrator = "gear6"
[grain]
L = 3e-3
spread = 0.1
[drop]
grains = 20
[sweep]
"grain.L_over_r" = [2.5, 4]
"material.mu" = [0.3, 0.5]
seeds = [1, 2]
)");
  const auto b = load(R"([sweep]
seeds = [2, 1]
"material.mu" = [0.5, 0.3]
"grain.L_over_r" = [4, 2.5]
[drop]
grains = 20
[grain]
spread = 0.1
L = 0.003
[scene]
integrator = "gear6"
effects = ["gravity", "contact", "springs", "platform"]
model = "composite"
[study]
name = "b"
)");
  ASSERT_EQ(a.runs.size(), 8u);
  EXPECT_EQ(sorted_ids(a), sorted_ids(b));
}

// The contact options (engine/effects/contact_params.hpp) came after thousands of stored runs:
// naming their defaults must keep those runs' ids, and another value is another scene.
TEST(RunIds, TheDefaultContactTreatmentKeepsTheIdAndAnotherChangesIt) {
  const auto plain = load(inline_study("s", "[sweep]\nseeds = [1, 2]\n"));
  const auto named = load(inline_study(
      "s", "[contact]\ncrossing = \"step\"\ndamping = \"normal\"\n[sweep]\nseeds = [1, 2]\n"));
  const auto swept = load(inline_study(
      "s", "[sweep]\n\"contact.crossing\" = [\"step\", \"resolved\"]\nseeds = [1, 2]\n"));
  const auto printed =
      load(inline_study("s", "[contact]\ndamping = \"printed\"\n[sweep]\nseeds = [1, 2]\n"));
  EXPECT_EQ(sorted_ids(named), sorted_ids(plain));
  ASSERT_EQ(swept.runs.size(), 4u);
  EXPECT_TRUE(contains_all(ids(swept), ids(plain)));
  const auto swept_ids = ids(swept), plain_ids = ids(plain);
  EXPECT_EQ(std::set<std::string>(swept_ids.begin(), swept_ids.end()).size(), 4u);
  for (const auto& id : ids(printed))
    EXPECT_EQ(std::count(plain_ids.begin(), plain_ids.end(), id), 0);
}

TEST(RunIds, AddingAnAxisValueKeepsTheExistingIds) {
  const auto before =
      load(inline_study("s", "[sweep]\n\"grain.L_over_r\" = [2.5, 4]\nseeds = [1, 2]\n"));
  const auto after =
      load(inline_study("s", "[sweep]\n\"grain.L_over_r\" = [2.5, 4, 16]\nseeds = [1, 2, 3]\n"));
  EXPECT_EQ(after.runs.size(), 9u);
  EXPECT_TRUE(contains_all(ids(after), ids(before)));
}

TEST(RunIds, TheSameRunInTwoStudiesHasTheSameId) {
  // A grid and a list study, with different names, the base inline in one and a file in the other.
  const auto grid =
      load(inline_study("grid", "[sweep]\n\"grain.L_over_r\" = [2.5, 4]\nseeds = [3]\n"));
  TempDir dir;
  dir.write("pile.toml", base_scene_sections);
  const auto path = dir.write("other.toml", R"([study]
name = "other"
base = "pile.toml"
[sweep]
mode = "list"
seeds = [3, 4]
[[sweep.set]]
"grain.L_over_r" = 4.0
)");
  const auto list = load_study(path);
  EXPECT_EQ(run_labelled(grid, "grain.L_over_r=4 seed=3").id,
            run_labelled(list, "grain.L_over_r=4 seed=3").id);
}

TEST(RunIds, DifferentSeedsOrValuesGiveDifferentIds) {
  const auto s = load(inline_study("d", R"(
[sweep]
"grain.L_over_r" = [2.5, 4, 4.000001]
"scene.integrator" = ["gear4", "gear6"]
seeds = { count = 10 }
)"));
  const auto v = ids(s);
  EXPECT_EQ(std::set<std::string>(v.begin(), v.end()).size(), 60u);
}

TEST(RunIds, DependOnTheModelVersion) {
  const auto s = load(inline_study("v", ""));
  EXPECT_FALSE(model_version().empty());
  EXPECT_NE(run_id(s.runs[0].params_json, "other-version"), s.runs[0].id);
}

TEST(RunIds, ARevisedEffectRenamesOnlyTheRunsOfScenesThatUseIt) {
  // The friction mend (revision 2) renames round-grain runs; composite runs keep the ids of
  // model version 9, so the stored composite piles stay this build's piles. The golden id is
  // the medium Fig. 3 pile of seed 4 in studies/paper/why/integrator_1100.sqlite.
  const auto composite = load(R"([study]
name = "c"
[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform", "sleeping"]
integrator = "verlet"
steps_per_contact = 10
[drop]
grains = 1100
[sweep]
seeds = [4]
)");
  EXPECT_EQ(composite.runs.at(0).id, "ee61c022bc816daf510c388f3a301ea4");
  EXPECT_EQ(composite.runs.at(0).id, run_id(composite.runs.at(0).params_json));
  const auto round = load(R"([study]
name = "r"
[scene]
model = "disk"
effects = ["gravity", "contact", "friction", "platform"]
[drop]
grains = 20
)");
  const auto& run = round.runs.at(0);
  EXPECT_EQ(model_version_of(run.scene.effects), std::string(model_version()) + " friction.2");
  EXPECT_EQ(run.id, run_id(run.params_json, std::string(model_version()) + " friction.2"));
  EXPECT_NE(run.id, run_id(run.params_json));
}

TEST(RunIds, ParamsAreTheFilesWordsOnlyPlusSeed) {
  const auto s = load(inline_study("p", "[sweep]\nseeds = [2]\n"));
  const auto& json = s.runs.at(0).params_json;
  EXPECT_EQ(json, R"({"drop":{"grains":20},"grain":{"L":0.003,"L_over_r":4},"scene":{"effects":)"
                  R"(["gravity","contact","springs","platform"],"model":"composite","seed":2}})");
}

}  // namespace sandpile::sweep::testing
