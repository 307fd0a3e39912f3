// The figure table and the study files of studies/paper agree: every variant's studies load,
// the runs that should be shared are the same runs (same ids), and the Fig. 2/3 sizes of the
// table are the sizes the files run and snapshot.
#include "analysis/reproduce/figure_registry.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "analysis/reproduce/study_runner.hpp"

namespace sandpile::reproduce {
namespace {

const std::filesystem::path studies_dir = SANDPILE_SOURCE_DIR "/studies/paper";

std::set<std::string> ids_of(const std::vector<LoadedStudy>& studies, std::string_view file) {
  std::set<std::string> ids;
  for (const auto& s : studies)
    if (s.file.filename() == file)
      for (const auto& r : s.study.runs) ids.insert(r.id);
  return ids;
}

bool subset(const std::set<std::string>& a, const std::set<std::string>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

TEST(FigureRegistry, OnlyListsFiguresInThePapersOrder) {
  auto all = parse_figure_list("");
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), figures().size());
  auto some = parse_figure_list("fig11,fig3,fig3");
  ASSERT_TRUE(some);
  EXPECT_EQ(*some, (std::vector<FigureId>{FigureId::fig3, FigureId::fig11}));
  auto bad = parse_figure_list("fig4");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("no figure 'fig4'"), std::string::npos);
  EXPECT_NE(bad.error().message.find("fig5-6"), std::string::npos);
}

TEST(FigureRegistry, PhiOfNRunsFromFiftyToThePileSize) {
  const auto medium = phi_of_n_sizes(pile_sizes(Variant::medium).composite_large);
  ASSERT_EQ(medium.size(), 13u);
  EXPECT_EQ(medium.front(), 50);
  EXPECT_EQ(medium.back(), 1100);
  EXPECT_TRUE(std::is_sorted(medium.begin(), medium.end()));
  EXPECT_EQ(phi_of_n_sizes(400).back(), 400);
  EXPECT_EQ(phi_of_n_sizes(40), (std::vector<int>{8, 16, 24, 32, 40}));
}

class EveryVariant : public ::testing::TestWithParam<Variant> {};

TEST_P(EveryVariant, StudiesLoadAndShareTheirRuns) {
  const Variant variant = GetParam();
  const auto all = parse_figure_list("");
  ASSERT_TRUE(all);
  const auto studies = load_figure_studies(*all, variant, studies_dir);
  ASSERT_EQ(studies.size(), 7u);
  std::set<std::string> names;
  for (const auto& s : studies) {
    EXPECT_FALSE(s.study.runs.empty()) << s.file;
    EXPECT_TRUE(names.insert(s.study.name).second) << "study name twice: " << s.study.name;
  }
  const auto fig2 = ids_of(studies, "fig2_snapshots.toml");
  const auto fig3 = ids_of(studies, "fig3_slope_vs_n.toml");
  EXPECT_EQ(fig2.size(), 2u);
  EXPECT_TRUE(subset(fig2, fig3)) << "Fig. 2 is the first seed of Fig. 3";
  const auto fig5 = ids_of(studies, "fig5_6_mass.toml");
  const auto fig7 = ids_of(studies, "fig7_avalanche_sizes.toml");
  EXPECT_TRUE(subset(fig5, fig7)) << "Fig. 5/6 is the first seed of Fig. 7";
  EXPECT_EQ(ids_of(studies, "fig8_waiting_times.toml"), fig7) << "Fig. 8 reads Fig. 7's runs";
}

TEST_P(EveryVariant, PileSizesAreWhatTheFilesRunAndSnapshot) {
  const Variant variant = GetParam();
  const PileSizes sizes = pile_sizes(variant);
  const auto studies = load_figure_studies({FigureId::fig2, FigureId::fig3}, variant, studies_dir);
  for (const auto& s : studies) {
    for (int n :
         {sizes.composite_small, sizes.composite_large, sizes.round_small, sizes.round_large})
      EXPECT_NE(std::find(s.study.snapshot_drops.begin(), s.study.snapshot_drops.end(), n),
                s.study.snapshot_drops.end())
          << s.file << " has no snapshot at " << n;
    for (const auto& run : s.study.runs) {
      const bool round = run.params_json.find("\"model\":\"disk\"") != std::string::npos;
      EXPECT_EQ(run.scene.drop.grains, round ? sizes.round_large : sizes.composite_large)
          << s.file << " " << run.label;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, EveryVariant,
                         ::testing::Values(Variant::full, Variant::medium, Variant::quick,
                                           Variant::ci),
                         [](const auto& info) { return std::string(variant_name(info.param)); });

}  // namespace
}  // namespace sandpile::reproduce
