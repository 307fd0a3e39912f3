// A tiny reproduction through the real binary: a studies directory holding the CI form of
// Fig. 11 with one composite shape and the round reference, 16 grains each, run, analysed and
// reported; then reported again from the finished database without running, which must give
// the same text byte for byte. And the report's markdown on hand-made sections.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "analysis/reproduce/report_writer.hpp"
#include "sweep/store/sqlite_db.hpp"
#include "sweep/study/run_identity.hpp"

namespace sandpile::reproduce {
namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void copy_with(const std::filesystem::path& from, const std::filesystem::path& to,
               const std::vector<std::pair<std::string, std::string>>& replace) {
  std::string text = read(from);
  for (const auto& [a, b] : replace) {
    const auto at = text.find(a);
    ASSERT_NE(at, std::string::npos) << a << " in " << from;
    text.replace(at, a.size(), b);
  }
  std::filesystem::create_directories(to.parent_path());
  std::ofstream(to) << text;
}

const std::filesystem::path paper_dir = SANDPILE_SOURCE_DIR "/studies/paper";

// A studies directory in dir with the paper's base scene: the figure files go in beside it.
std::filesystem::path studies_in(const std::filesystem::path& dir) {
  const auto studies = dir / "paper";
  std::filesystem::create_directories(studies / "scenes");
  std::filesystem::copy_file(paper_dir / "scenes/composite_pile.toml",
                             studies / "scenes/composite_pile.toml");
  return studies;
}

TEST(Reproduce, TinyReportRegeneratesIdentically) {
  analysis::testing::TempDir dir;
  const std::filesystem::path& src = paper_dir;
  const auto studies = studies_in(dir.path());
  copy_with(src / "ci/fig11_shape.toml", studies / "ci/fig11_shape.toml",
            {{"[2.5, 4, 12]", "[4]"}});
  copy_with(src / "ci/fig11_round.toml", studies / "ci/fig11_round.toml", {});
  const auto db = dir.path() / "tiny.sqlite";
  const auto out = dir.path() / "out";
  const std::string base = fmt::format(
      "'{}' reproduce --ci --only fig10,fig11 --studies '{}' --db '{}' --out '{}' --threads 2 -q",
      SANDPILE_BINARY, studies.string(), db.string(), out.string());
  ASSERT_EQ(std::system(base.c_str()), 0) << base;
  const std::string first = read(out / "REPORT-ci.md");
  ASSERT_EQ(std::system((base + " --no-run").c_str()), 0);
  EXPECT_EQ(read(out / "REPORT-ci.md"), first);
  EXPECT_NE(first.find("| S(L/r = 4) (Fig. 10) | 0.216 | 0.21639 | reproduced |"),
            std::string::npos)
      << first;
  // A misprint is an erratum, listed apart, not a result we failed to reproduce.
  EXPECT_NE(first.find("Eq. 17 second branch | 1.5335 (printed formula) | 0.6250 (disk areas) | "
                       "erratum |"),
            std::string::npos);
  EXPECT_NE(first.find("| `paper-ci-fig11` | "), std::string::npos);
  EXPECT_NE(first.find(fmt::format("Model version {} (", sweep::model_version())),
            std::string::npos)
      << "the report states the model version of its runs";
  EXPECT_NE(first.find("1 / 1 | 0 | 16 |"), std::string::npos) << "runs done, drops";
  EXPECT_TRUE(std::filesystem::exists(out / "figures-ci/fig10-shape-value.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "figures-ci/fig11-slope-vs-shape.png"));

  // The same store after an upgrade still holds the study's runs of the old model version,
  // under other ids. They are not this model's results: the report must not change.
  {
    store::SqliteDb store = store::open_store(db);
    store.exec(
        "CREATE TEMP TABLE old_run AS SELECT * FROM runs WHERE status = 'done' LIMIT 1;"
        "CREATE TEMP TABLE old_sr AS SELECT study, position FROM study_runs WHERE run_id = "
        "(SELECT id FROM old_run);"
        "CREATE TEMP TABLE old_drops AS SELECT * FROM drops WHERE run_id = (SELECT id FROM "
        "old_run);"
        "UPDATE old_run SET id = 'an-older-model-version';"
        "UPDATE old_drops SET run_id = 'an-older-model-version', slope_deg = slope_deg + 20;"
        "INSERT INTO runs SELECT * FROM old_run;"
        "INSERT INTO study_runs (study, run_id, position) SELECT study, "
        "'an-older-model-version', position FROM old_sr;"
        "INSERT INTO drops SELECT * FROM old_drops;");
    auto copied =
        store.prepare("SELECT count(*) FROM drops WHERE run_id = 'an-older-model-version'");
    ASSERT_TRUE(copied.step());
    ASSERT_GT(copied.column_int(0), 0);
  }
  ASSERT_EQ(std::system((base + " --no-run").c_str()), 0);
  EXPECT_EQ(read(out / "REPORT-ci.md"), first);
}

// Fig. 3's follow-up of the smaller, steeper pile reads the stored piles of its runs: two seeds
// of the CI form, whose snapshots at 8 and 16 grains give the stretch table and the reason.
TEST(Reproduce, Fig3ComparesTheFlanksOfTheStoredPiles) {
  analysis::testing::TempDir dir;
  const auto studies = studies_in(dir.path());
  copy_with(paper_dir / "ci/fig3_slope_vs_n.toml", studies / "ci/fig3_slope_vs_n.toml",
            {{"seeds = [1]", "seeds = [1, 2]"}});
  const auto db = dir.path() / "fig3.sqlite";
  const auto out = dir.path() / "out";
  const std::string command = fmt::format(
      "'{}' reproduce --ci --only fig3 --studies '{}' --db '{}' --out '{}' --threads 2 -q",
      SANDPILE_BINARY, studies.string(), db.string(), out.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string report = read(out / "REPORT-ci.md");
  EXPECT_NE(report.find("### Why a smaller pile is steeper"), std::string::npos) << report;
  for (const char* row : {"| composite grains | 8 | 2 |", "| composite grains | 16 | 2 |",
                          "| round grains | 15 | 2 |", "| round grains | 30 | 2 |"})
    EXPECT_NE(report.find(row), std::string::npos) << row;
  EXPECT_NE(report.find("In short, the "), std::string::npos) << report;
  EXPECT_NE(report.find("(the middle of the flank, "), std::string::npos) << report;
  // The summary row carries the reason only for a difference that is there.
  const auto summary = report.find("| Φ(N = 8) − Φ(N = 16), composite grains |");
  ASSERT_NE(summary, std::string::npos);
  const std::string row = report.substr(summary, report.find('\n', summary) - summary);
  EXPECT_EQ(row.find("**not reproduced**") != std::string::npos,
            row.find("; why: the ") != std::string::npos)
      << row;
}

TEST(Reproduce, UnknownFigureIsRefusedBeforeAnythingRuns) {
  analysis::testing::TempDir dir;
  const auto db = dir.path() / "none.sqlite";
  const std::string command =
      fmt::format("'{}' reproduce --ci --only fig4 --studies '{}' --db '{}' -q 2>/dev/null",
                  SANDPILE_BINARY, SANDPILE_SOURCE_DIR "/studies/paper", db.string());
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(Reproduce, TwoVariantsAtOnceAreRefused) {
  analysis::testing::TempDir dir;
  const auto db = dir.path() / "none.sqlite";
  const std::string command =
      fmt::format("'{}' reproduce --medium --quick --studies '{}' --db '{}' -q 2>/dev/null",
                  SANDPILE_BINARY, SANDPILE_SOURCE_DIR "/studies/paper", db.string());
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(ReportWriter, TableCellsEscapePipesAndCountVerdicts) {
  ReportInputs in;
  in.variant = Variant::quick;
  in.command = "sandpile reproduce --quick";
  in.database = "x.sqlite";
  in.sweep_span_s = 12;
  in.sections.push_back({FigureId::fig3,
                         "Fig. 3",
                         "body\n",
                         {{"a|b", "1", "2", Verdict::agree, ""},
                          {"c", "1", "3", Verdict::disagree, "n"},
                          {"e", "yes", "4 ± 9", Verdict::undetermined, "wide"}}});
  in.model_version = "8";
  const std::string md = report_markdown(in);
  EXPECT_NE(md.find("| a\\|b | 1 | 2 | reproduced | – |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | 1 | 3 | **not reproduced** | – | n |"), std::string::npos);
  EXPECT_NE(md.find("3 rows: 1 reproduced, 1 not reproduced, 1 undetermined"), std::string::npos);
  EXPECT_NE(md.find("Model version 8 ("), std::string::npos);
  EXPECT_NE(md.find("### What we cannot decide"), std::string::npos);
  EXPECT_NE(md.find("- e: the paper says yes, we find 4 ± 9 (wide).\n"), std::string::npos);
  EXPECT_NE(md.find("not the paper's regime"), std::string::npos);
  EXPECT_NE(md.find("### Where we disagree"), std::string::npos);
  EXPECT_NE(md.find("- c: the paper says 1, we find 3 (n).\n"), std::string::npos);
  EXPECT_EQ(report_markdown(in), md);
  EXPECT_EQ(report_file_name(Variant::full), "REPORT.md");
  EXPECT_EQ(figures_dir_name(Variant::ci), "figures-ci");
  EXPECT_EQ(report_file_name(Variant::medium), "REPORT-medium.md");
  in.variant = Variant::medium;
  EXPECT_NE(report_markdown(in).find("# Reproducing Buchholtz & Pöschel (1994), medium variant"),
            std::string::npos);
}

TEST(ReportWriter, ErrataAndMeaninglessRowsAreListedApartAndUndecidedOnesSayWhatWouldDecide) {
  ReportInputs in;
  in.variant = Variant::medium;
  in.command = "sandpile reproduce --medium";
  in.database = "x.sqlite";
  TableRow open{"e", "yes", "4 ± 9", Verdict::undetermined, "wide"};
  open.to_decide = "12 more piles (17 in all) would decide it at 80 % power";
  TableRow slope{"a", "≈ 130°", "66", Verdict::not_meaningful, "the line is rejected"};
  slope.integrator = "Verlet at t_c/10";
  in.sections.push_back(
      {FigureId::fig11,
       "Fig. 11",
       "body\n",
       {open,
        slope,
        {"Eq. 17", "1.5 (printed formula)", "0.6 (disk areas)", Verdict::erratum, "SPEC 8.4"},
        {"Φ(1100)", "≈ 21°", "23", Verdict::disagree, ""}}});
  FollowUpSection follow;
  follow.heading = "Does the integrator change the 1100-grain pile?";
  follow.done = 5, follow.planned = 16;
  follow.store_found = true;
  follow.explains = {"Φ(1100)"};
  follow.body = "the per-pile table\n";
  in.follow_ups.push_back(follow);
  const std::string md = report_markdown(in);
  EXPECT_NE(md.find("4 rows: 0 reproduced, 1 not reproduced, 1 undetermined, 1 erratum, 1 not "
                    "meaningful"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### Errata of the paper"), std::string::npos);
  EXPECT_NE(md.find("- Eq. 17: printed 1.5 (printed formula), computed 0.6 (disk areas) (SPEC "
                    "8.4).\n"),
            std::string::npos);
  EXPECT_NE(md.find("### Not meaningful"), std::string::npos);
  EXPECT_NE(md.find("| a | ≈ 130° | 66 | not meaningful | Verlet at t_c/10 |"), std::string::npos);
  EXPECT_NE(md.find(" To decide: 12 more piles (17 in all) would decide it at 80 % power."),
            std::string::npos);
  // A row a follow-up explains says how far the follow-up got until it is done.
  EXPECT_NE(md.find("- Φ(1100): the paper says ≈ 21°, we find 23. Follow-up: Does the integrator "
                    "change the 1100-grain pile?: under way, 5 of 16 runs done.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Why we disagree: follow-up studies"), std::string::npos);
  EXPECT_NE(md.find("the per-pile table"), std::string::npos);
  // Done, the follow-up's computed reason replaces the progress.
  in.follow_ups[0].complete = true;
  in.follow_ups[0].reason = "Gear-6 − Verlet: 0.10 ± 0.20";
  EXPECT_NE(report_markdown(in).find("Follow-up: Gear-6 − Verlet: 0.10 ± 0.20 (Does the "),
            std::string::npos);
}

// The medium report from the committed store (model version 9): the verdicts issue #34 found
// overclaimed are now what their own rules say, and the line test is the lack-of-fit F test.
TEST(Reproduce, MediumVerdictsFromTheCommittedStore) {
  const auto store = paper_dir / "paper-medium.sqlite";
  if (!std::filesystem::exists(store)) GTEST_SKIP() << "no " << store;
  if (sweep::model_version() != std::string_view("9"))
    GTEST_SKIP() << "the committed medium store is model version 9";
  analysis::testing::TempDir dir;
  std::filesystem::copy_file(store, dir.path() / "medium.sqlite");
  const auto out = dir.path() / "out";
  const std::string command = fmt::format(
      "'{}' reproduce --medium --no-run --only fig3,fig10,fig11 --bootstrap 0 --studies '{}' "
      "--db '{}' --out '{}' --why '{}' -q",
      SANDPILE_BINARY, paper_dir.string(), (dir.path() / "medium.sqlite").string(), out.string(),
      (dir.path() / "why").string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string report = read(out / "REPORT-medium.md");
  const auto row = [&](std::string_view start) {
    const auto at = report.find(fmt::format("| {} |", start));
    return at == std::string::npos ? std::string("(no row)")
                                   : report.substr(at, report.find('\n', at) - at);
  };
  // Paired by pile: 3.22 ± 0.96°, t(4) 95 % [0.55, 5.88]: reaches inside ±1°.
  const std::string size = row("Φ(N = 300) − Φ(N = 1100), composite grains");
  EXPECT_NE(size.find("3.22 ± 0.96°, 95 % [0.55, 5.88]"), std::string::npos) << size;
  EXPECT_NE(size.find("| undetermined |"), std::string::npos) << size;
  // Round grains at the step of friction revision 2 (studies/paper/why/README.md): before the
  // mend the same piles gave 2.44 ± 0.92°, [−0.13, 5.01], the flattening of a friction that
  // chattered; now they hardly flatten from 200 to 400 grains.
  const std::string round = row("Φ, round grains with friction, N = 200 and 400");
  EXPECT_NE(round.find("0.61 ± 0.70°, 95 % [-1.32, 2.55]"), std::string::npos) << round;
  EXPECT_NE(round.find("| undetermined |"), std::string::npos) << round;
  // Over both branches the line is rejected by F(7, 36) = 4.06, p = 0.002: its slope is not
  // meaningful; on the lower branch p = 0.012 leaves the line undetermined.
  const std::string line = row("Φ = a·S + b describes the points, both branches");
  EXPECT_NE(line.find("F(7, 36) = 4.06, p = 0.002"), std::string::npos) << line;
  EXPECT_NE(line.find("**not reproduced**"), std::string::npos) << line;
  const std::string lower = row("Φ = a·S + b describes the points, lower branch");
  EXPECT_NE(lower.find("F(4, 24) = "), std::string::npos) << lower;
  EXPECT_NE(lower.find("p = 0.012"), std::string::npos) << lower;
  EXPECT_NE(lower.find("| undetermined |"), std::string::npos) << lower;
  EXPECT_NE(row("a in Φ = a·S + b, both branches").find("| not meaningful |"), std::string::npos);
  EXPECT_NE(row("ρ/ρ0 for L/r = 2.5 keeping the mass of L/r = 4, Eq. 17 second branch")
                .find("| erratum |"),
            std::string::npos);
  // Every undetermined row of the list says what would decide it.
  const auto list = report.find("### What we cannot decide");
  ASSERT_NE(list, std::string::npos);
  const std::string open = report.substr(list, report.find("\n### ", list + 1) - list);
  for (std::size_t at = open.find("\n- "); at != std::string::npos;
       at = open.find("\n- ", at + 1)) {
    const std::string item = open.substr(at + 1, open.find('\n', at + 1) - at - 1);
    EXPECT_NE(item.find(" To decide: "), std::string::npos) << item;
  }
  // And it is the same text again.
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(read(out / "REPORT-medium.md"), report);
}

}  // namespace
}  // namespace sandpile::reproduce
