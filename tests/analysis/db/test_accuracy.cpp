// `analyze accuracy` on a store built here: which run is the reference of a family, and the
// errors measured against it, for probes (trajectory samples) and piles (slopes over seeds).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "analysis/db/accuracy_source.hpp"
#include "analysis/db/accuracy_table.hpp"
#include "analysis/db/register_db_analyses.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::analysis::db {
namespace {

struct HandMadeRun {
  store::RunSpec spec;
  std::vector<store::RunScalar> results;
  double shift_m = 0;  // probes: sample positions offset from the reference's by this in x
  double wall_s = 1;
};

// Probes: gear6 at t_c/160 (the reference), gear6 at t_c/40 and verlet at t_c/160 (as fine,
// but not the preferred integrator). Piles, two seeds each: gear6 at t_c/80 (the reference)
// and gear6 at t_c/31 (capped), with slopes chosen so the differences are known.
std::vector<HandMadeRun> hand_made_runs() {
  std::vector<HandMadeRun> runs;
  auto probe = [&](std::string id, std::string integrator, double steps, double shift) {
    HandMadeRun r;
    r.spec.id = id;
    r.spec.params_json =
        fmt::format(R"({{"body":[{{"kind":"disk","r":0.0015}}],"run":{{"until":0.004}},)"
                    R"("scene":{{"effects":["contact"],"integrator":"{}","model":"disk","seed":1,)"
                    R"("steps_per_contact":{}}}}})",
                    integrator, steps);
    r.spec.seed = 1, r.spec.model = "disk";
    r.results = {
        {"contact_steps", steps, "1"}, {"dt_capped", 0, "1"}, {"steps_total", 10 * steps, "1"}};
    r.shift_m = shift;
    r.wall_s = steps / 100;
    runs.push_back(r);
  };
  probe("p-gear6-160", "gear6", 160, 0);
  probe("p-gear6-40", "gear6", 40, 3e-6);
  probe("p-verlet-160", "verlet", 160, 1e-6);
  auto pile = [&](std::string id, double steps, bool capped, int seed, double slope) {
    HandMadeRun r;
    r.spec.id = id;
    r.spec.params_json = fmt::format(
        R"({{"drop":{{"grains":100}},"scene":{{"effects":["contact","gravity","platform",)"
        R"("sleeping","springs"],"seed":{},"steps_per_contact":{}}}}})",
        seed, capped ? 20 : steps);
    r.spec.seed = seed, r.spec.model = "composite", r.spec.l_over_r = 4, r.spec.grains = 100;
    r.results = {{"contact_steps", steps, "1"},
                 {"dt_capped", capped ? 1.0 : 0.0, "1"},
                 {"slope_mean_deg", slope, "deg"}};
    r.wall_s = steps;
    runs.push_back(r);
  };
  pile("s-80-1", 80, false, 1, 20.0);
  pile("s-80-2", 80, false, 2, 21.0);
  pile("s-31-1", 31.25, true, 1, 20.5);
  pile("s-31-2", 31.25, true, 2, 22.0);
  return runs;
}

std::filesystem::path build_store(const std::filesystem::path& dir) {
  const auto path = dir / "accuracy.sqlite";
  store::ResultStore store(path);
  const auto runs = hand_made_runs();
  std::vector<store::RunSpec> specs;
  for (const auto& r : runs) specs.push_back(r.spec);
  store.register_study("hand_made", "# hand made", specs);
  while (auto claim = store.claim_next("hand_made", "test", std::chrono::seconds(60))) {
    for (const auto& r : runs) {
      if (r.spec.id != claim->run_id) continue;
      if (r.spec.grains == 0) {
        for (int k = 1; k <= 2; ++k) {  // two disks at two instants
          PileSnapshot s;
          s.drop = k, s.time_s = 2e-3 * k;
          s.x_m = {0.001 * k + r.shift_m, 0.002 + r.shift_m};
          s.y_m = {0, 0};
          s.radius_m = {1.5e-3, 1.5e-3}, s.vx_m_s = {0, 0}, s.vy_m_s = {0, 0}, s.grain = {0, 1};
          store.save_snapshot(r.spec.id, s);
        }
      }
      store.finish_run({claim->run_id, "test", {}, r.results, r.wall_s, "host", "test"});
    }
  }
  return path;
}

const AccuracyRow& row_of(const AccuracyTable& t, const std::vector<AccuracyRun>& runs,
                          const std::string& id) {
  for (const AccuracyRow& r : t.rows)
    for (std::size_t i : r.runs)
      if (runs[i].id == id) return r;
  throw std::runtime_error("no row holds run " + id);
}

TEST(AnalyzeAccuracy, FinestRunIsTheReferenceAndTheErrorsAreMeasuredAgainstIt) {
  testing::TempDir dir;
  const auto db = build_store(dir.path());
  auto reader = ResultsReader::open(db);
  ASSERT_TRUE(reader);
  auto selected = reader->select_runs({});
  ASSERT_TRUE(selected);
  auto runs = load_accuracy_runs(db, *selected);
  ASSERT_TRUE(runs) << runs.error().message;
  auto table = accuracy_table(*runs);
  ASSERT_TRUE(table) << table.error().message;
  ASSERT_EQ(table->families.size(), 2u);
  EXPECT_TRUE(table->notes.empty());

  // Probes: gear6 at t_c/160 wins the tie with verlet at the same step.
  const AccuracyRow& ref = row_of(*table, *runs, "p-gear6-160");
  EXPECT_TRUE(ref.reference);
  EXPECT_EQ(ref.trajectory_error_m, 0.0);
  const AccuracyRow& coarse = row_of(*table, *runs, "p-gear6-40");
  EXPECT_FALSE(coarse.reference);
  EXPECT_NEAR(coarse.trajectory_error_m, 3e-6, 1e-15);
  EXPECT_NEAR(row_of(*table, *runs, "p-verlet-160").trajectory_error_m, 1e-6, 1e-15);
  EXPECT_DOUBLE_EQ(coarse.wall_s, 0.4);
  EXPECT_DOUBLE_EQ(coarse.steps, 400);
  const AccuracyFamily& probes = table->families[ref.family];
  EXPECT_EQ(probes.kind, AccuracyKind::trajectory);
  EXPECT_TRUE(probes.step_sweep);

  // Piles: t_c/80 is the reference; the capped step differs by +0.5 and +1.0 deg per seed.
  const AccuracyRow& fine = row_of(*table, *runs, "s-80-1");
  EXPECT_TRUE(fine.reference);
  EXPECT_EQ(fine.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(fine.slope_deg, 20.5);
  const AccuracyRow& capped = row_of(*table, *runs, "s-31-2");
  EXPECT_TRUE(capped.settings.capped);
  EXPECT_DOUBLE_EQ(capped.settings.contact_steps, 31.25);
  EXPECT_DOUBLE_EQ(capped.slope_deg, 21.25);
  EXPECT_NEAR(capped.slope_diff_deg, 0.75, 1e-12);
  EXPECT_NEAR(capped.slope_diff_sem_deg, 0.25, 1e-12);  // sd of (0.5, 1.0) over √2
  EXPECT_NEAR(capped.slope_rms_diff_deg, std::sqrt((0.25 + 1.0) / 2), 1e-12);
  EXPECT_NEAR(capped.slope_seed_sd_deg, std::sqrt(2.25 / 2), 1e-12);
  EXPECT_EQ(table->families[capped.family].kind, AccuracyKind::slope);
}

// The contact's crossing treatment is a knob, like the step: restitution probes that differ only
// in it are one family, with a row for each treatment at each step.
TEST(AnalyzeAccuracy, BothCrossingTreatmentsAreRowsOfOneFamily) {
  std::vector<AccuracyRun> runs;
  for (const char* crossing : {"", "resolved"})
    for (const double steps : {20.0, 40.0}) {
      AccuracyRun r;
      r.id = fmt::format("p-{}-{}", crossing, steps);
      r.params = {{"scene.model", "disk"},
                  {"scene.integrator", "verlet"},
                  {"scene.steps_per_contact", fmt::format("{}", steps)},
                  {"run.until", "0.004"},
                  {"body[0].r", "0.0015"}};
      if (*crossing) r.params.emplace("contact.crossing", crossing);
      r.results = {{"contact_steps", steps},
                   {"dt_capped", 0},
                   {"restitution_error_abs_mean", *crossing ? 0.5 / steps : 1 / steps}};
      r.samples = {{0.004, {0.0, 0.003}, {0.0, 0.0}}};
      runs.push_back(r);
    }
  auto table = accuracy_table(runs);
  ASSERT_TRUE(table) << table.error().message;
  ASSERT_EQ(table->families.size(), 1u);
  EXPECT_EQ(table->families[0].kind, AccuracyKind::restitution);
  ASSERT_EQ(table->families[0].rows.size(), 4u);
  const AccuracyRow& resolved = row_of(*table, runs, "p-resolved-20");
  EXPECT_EQ(resolved.settings.crossing, "resolved");
  EXPECT_EQ(resolved.settings.overrides, "contact.crossing=resolved");
  EXPECT_DOUBLE_EQ(resolved.restitution_error, 0.025);
  EXPECT_EQ(row_of(*table, runs, "p--20").settings.crossing, "step");
}

std::string analyze_accuracy(const std::filesystem::path& db) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  CLI::App app("sandpile");
  register_analyze_with_database(app, {out, err});
  const std::string path = db.string();
  const char* argv[] = {"sandpile", "analyze", "accuracy", path.c_str(), "--no-plot"};
  EXPECT_NO_THROW(app.parse(5, argv));
  std::rewind(out);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, out)) > 0;) text.append(buffer, n);
  std::fclose(out), std::fclose(err);
  return text;
}

TEST(AnalyzeAccuracy, CommandPrintsTheTableWithTheReferenceMarked) {
  testing::TempDir dir;
  const std::string text = analyze_accuracy(build_store(dir.path()));
  EXPECT_NE(text.find("7 runs in 2 families (per study)"), std::string::npos) << text;
  // The reference row of the probes, and the coarse row with its error.
  EXPECT_NE(text.find("gear6       160.0"), std::string::npos) << text;
  EXPECT_NE(text.find("3.000e-06"), std::string::npos) << text;
  EXPECT_NE(text.find("31.2*"), std::string::npos) << text;
  EXPECT_NE(text.find("+0.750 ± 0.250"), std::string::npos) << text;
}

// A second study holds the capped pile runs and a set without sleeping at the same step: it is
// its own family with that set as reference, although the first study's t_c/80 runs are finer.
TEST(AnalyzeAccuracy, EachStudyKeepsItsOwnReference) {
  testing::TempDir dir;
  const auto db = build_store(dir.path());
  {
    store::ResultStore store(db);
    std::vector<store::RunSpec> specs;
    for (const auto& r : hand_made_runs())
      if (r.spec.id.starts_with("s-31")) specs.push_back(r.spec);
    std::vector<HandMadeRun> awake;
    for (int seed : {1, 2}) {
      HandMadeRun r;
      r.spec.id = fmt::format("n-{}", seed);
      r.spec.params_json = fmt::format(
          R"({{"drop":{{"grains":100}},"scene":{{"effects":["contact","gravity","platform",)"
          R"("springs"],"seed":{},"steps_per_contact":20}}}})",
          seed);
      r.spec.seed = seed, r.spec.model = "composite", r.spec.l_over_r = 4, r.spec.grains = 100;
      r.results = {{"contact_steps", 31.25, "1"},
                   {"dt_capped", 1, "1"},
                   {"slope_mean_deg", seed == 1 ? 23.0 : 25.0, "deg"}};
      specs.push_back(r.spec);
      awake.push_back(r);
    }
    store.register_study("thresholds", "# hand made", specs);
    while (auto claim = store.claim_next("thresholds", "test", std::chrono::seconds(60)))
      for (const auto& r : awake)
        if (r.spec.id == claim->run_id)
          store.finish_run({claim->run_id, "test", {}, r.results, 90, "host", "test"});
  }
  const std::string text = analyze_accuracy(db);
  EXPECT_NE(text.find("11 runs in 3 families (per study)"), std::string::npos) << text;
  // In 'hand_made' the capped runs are still measured against t_c/80 …
  EXPECT_NE(text.find("+0.750 ± 0.250"), std::string::npos) << text;
  // … and in 'thresholds' against the runs without sleeping: (20.5 − 23, 22 − 25).
  EXPECT_NE(text.find("study 'thresholds'"), std::string::npos) << text;
  EXPECT_NE(text.find("-2.750 ± 0.250"), std::string::npos) << text;
}

}  // namespace
}  // namespace sandpile::analysis::db
