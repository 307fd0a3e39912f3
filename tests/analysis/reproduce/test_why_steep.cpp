// The N = 300 sensitivity follow-up (issue #34, item 2): which variant moves Φ by ≥ 1°, which
// cannot be told and what would tell it, read from a small synthetic store of a study file's
// own runs; nothing but how to run it without a store.
#include "analysis/reproduce/why_steep.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../db_cli.hpp"
#include "../temp_dir.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {
namespace {

const std::filesystem::path steep_paper_dir = SANDPILE_SOURCE_DIR "/studies/paper";

const FollowUpStudy& steep_study() {
  for (const auto& s : follow_up_studies())
    if (s.id == FollowUpId::steep_300) return s;
  throw std::logic_error("no steep_300 follow-up");
}

// Φ per pile: a reference near 25°, one variant 2° steeper with the same spread, one 0.2°
// steeper with a spread of 2°.
const std::vector<double> reference_phi{25.0, 25.4, 24.6, 25.2, 24.8};
const std::vector<double> steeper{27.0, 27.4, 26.6, 27.2, 26.8};
const std::vector<double> wide{25.2 - 2.5, 25.2 + 2.5, 25.2 - 1.0, 25.2 + 1.0, 25.2};

TEST(WhySteep, ATwoDegreeShiftMovesAndASmallWideOneIsUndetermined) {
  const auto effects =
      sensitivity_effects({{"ref", reference_phi, 5}, {"steeper", steeper, 5}, {"wide", wide, 5}});
  ASSERT_EQ(effects.size(), 3u);
  EXPECT_FALSE(effects[0].difference);
  ASSERT_TRUE(effects[1].difference);
  EXPECT_NEAR(effects[1].difference->difference, 2.0, 1e-12);
  EXPECT_EQ(effects[1].moves, Verdict::disagree);
  EXPECT_EQ(moves_text(effects[1]), "yes, by ≥ 1°");
  EXPECT_EQ(effects[2].moves, Verdict::undetermined);
  ASSERT_TRUE(effects[2].seeds_each);
  EXPECT_GT(*effects[2].seeds_each, 5u);
  EXPECT_EQ(effects[2].seeds_each,
            analysis::seeds_each_to_decide(1.0 - std::abs(effects[2].difference->difference),
                                           effects[2].phi->sd, effects[0].phi->sd));
  // The paper's 21° lies outside one tight pile's interval, inside the wide one's.
  EXPECT_FALSE(effects[0].holds_paper);
  EXPECT_TRUE(effects[2].holds_paper);
}

TEST(WhySteep, ATightNullEffectIsDecidedNotToMove) {
  const std::vector<double> same{25.05, 25.35, 24.65, 25.25, 24.75};
  const auto effects = sensitivity_effects({{"ref", reference_phi, 5}, {"same", same, 5}});
  EXPECT_EQ(effects[1].moves, Verdict::agree);
  EXPECT_EQ(moves_text(effects[1]), "no, within ±1°");
}

// A studies directory with a three-set version of the sensitivity study (the file's own sets
// are whatever it holds) and a store of its runs with the Φ above in their second halves.
struct SteepFixture {
  analysis::testing::TempDir dir;
  std::filesystem::path studies = dir.path() / "paper";
  std::filesystem::path why = studies / "why";
  SteepFixture() {
    std::filesystem::create_directories(studies / "scenes");
    std::filesystem::create_directories(why);
    std::filesystem::copy_file(steep_paper_dir / "scenes/composite_pile.toml",
                               studies / "scenes/composite_pile.toml");
    std::ofstream(why / "sensitivity_300.toml") << R"([study]
name = "why-sensitivity-300"
base = "../scenes/composite_pile.toml"
[drop]
grains = 20
[sweep]
mode = "list"
seeds = { count = 5, base = 1 }
[[sweep.set]]
"grain.spread" = 0.1
[[sweep.set]]
"drop.height" = 2e-2
[[sweep.set]]
"drop.v_rest" = 1e-2
)";
  }
  void store(std::size_t sets) {
    const auto plan = sweep::load_study((why / "sensitivity_300.toml").string());
    std::vector<analysis::testing::Synthetic> runs;
    for (std::size_t i = 0; i < plan.runs.size() && i < 5 * sets; ++i) {
      const auto& phi = i < 5 ? reference_phi : i < 10 ? steeper : wide;
      analysis::testing::Synthetic r{plan.runs[i].spec(), {}};
      for (int k = 1; k <= 20; ++k) {
        DropRecord d;
        d.drop = k;
        d.settled = 1;
        d.slope_deg = k <= 10 ? 40.0 : phi[i % 5];  // the first half is the transient
        r.drops.push_back(d);
      }
      runs.push_back(std::move(r));
    }
    analysis::testing::build_store(why / "sensitivity_300.sqlite", plan.name, runs);
  }
};

TEST(WhySteep, TheStoreTableDecidesPerVariantOfTheStudyFile) {
  SteepFixture f;
  f.store(3);
  const FollowUpSection s = reproduce_why_steep({Variant::medium, f.studies, f.why}, steep_study());
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.done, 15u);
  const std::string& b = s.body;
  EXPECT_NE(b.find("| 1 | grain.spread=0.1 (reference) | 5 of 5 | 25.00 ± 0.14 |"),
            std::string::npos)
      << b;
  EXPECT_NE(b.find("| 2 | drop.height=0.02 | 5 of 5 | 27.00 ± 0.14 |"), std::string::npos) << b;
  EXPECT_NE(b.find("| yes, by ≥ 1° |"), std::string::npos) << b;
  EXPECT_NE(b.find("undetermined; "), std::string::npos) << b;
  EXPECT_NE(b.find("Factors that move Φ(20) by ≥ 1°: `drop.height=0.02`. Undetermined: "
                   "`drop.v_rest=0.01`."),
            std::string::npos)
      << b;
  EXPECT_NE(s.reason.find("`drop.height=0.02`"), std::string::npos) << s.reason;
}

TEST(WhySteep, AStudyUnderWayGivesNoReason) {
  SteepFixture f;
  f.store(2);
  const FollowUpSection s = reproduce_why_steep({Variant::medium, f.studies, f.why}, steep_study());
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.done, 10u);
  EXPECT_TRUE(s.reason.empty());
  EXPECT_EQ(follow_up_line(s),
            std::string(steep_study().title) + ": under way, 10 of 15 runs done");
}

TEST(WhySteep, WithoutAStoreItSaysOnlyHowToRunIt) {
  SteepFixture f;
  const FollowUpSection s = reproduce_why_steep({Variant::medium, f.studies, f.why}, steep_study());
  EXPECT_TRUE(s.not_run);
  EXPECT_EQ(
      s.body,
      "Not yet run: `studies/paper/why/sensitivity_300.toml`, `build/sandpile run "
      "studies/paper/why/sensitivity_300.toml --db studies/paper/why/sensitivity_300.sqlite`.\n");
  EXPECT_EQ(follow_up_line(s), std::string(steep_study().title) + ": not yet run");
}

}  // namespace
}  // namespace sandpile::reproduce
