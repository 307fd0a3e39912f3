// Machine-readable summaries of the store commands (one JSON document on stdout, prose on
// stderr, read here with nlohmann-json as another program would), output folders made on demand,
// and the benchmark's missing figures as null.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

using Json = nlohmann::ordered_json;

// The whole of stdout must be one JSON document (a prefix that parses is not enough).
Json one_object(const std::string& out) {
  const Json j = Json::parse(out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not one JSON document: " << out;
  EXPECT_TRUE(j.is_object()) << out;
  return j.is_object() ? j : Json::object();
}

std::vector<std::string> keys(const Json& object) {
  std::vector<std::string> names;
  for (auto it = object.begin(); it != object.end(); ++it) names.push_back(it.key());
  return names;
}

const Json counts_after_two_done = {
    {"done", 2}, {"failed", 0}, {"pending", 0}, {"running", 0}, {"total", 2}};

TEST(StoreOutputs, RunAndStatusSummariseAsJson) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  const Ran run = run_in(dir, "run tiny.toml --db results/today/r.sqlite --threads 1 -q --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const Json summary = one_object(run.out);
  EXPECT_EQ(keys(summary),
            (std::vector<std::string>{"study", "db", "finished", "failed", "interrupted", "workers",
                                      "wall_s", "engine_s", "stop_signal", "before", "after",
                                      "all_done"}));
  EXPECT_EQ(summary["study"], "tiny");
  EXPECT_EQ(summary["finished"], 2);
  EXPECT_EQ(summary["after"], counts_after_two_done) << run.out;
  EXPECT_EQ(keys(summary["after"]),
            (std::vector<std::string>{"done", "failed", "pending", "running", "total"}));
  EXPECT_EQ(summary["all_done"], true);
  EXPECT_TRUE(summary["wall_s"].is_number()) << run.out;
  ASSERT_TRUE(std::filesystem::exists(dir / "results/today/r.sqlite"));

  const Ran status = run_in(dir, "status results/today/r.sqlite --json");
  ASSERT_EQ(status.status, 0) << status.err;
  const Json store = one_object(status.out);
  EXPECT_EQ(keys(store),
            (std::vector<std::string>{"store", "studies", "failed_runs", "running_runs"}));
  EXPECT_EQ(store["store"], "results/today/r.sqlite");
  ASSERT_EQ(store["studies"].size(), 1u) << status.out;
  EXPECT_EQ(store["studies"][0]["study"], "tiny");
  EXPECT_EQ(store["studies"][0]["done"], 2);
  EXPECT_EQ(store["failed_runs"], Json::array());
  EXPECT_EQ(store["running_runs"], Json::array());

  const Ran csv = run_in(dir, "status results/today/r.sqlite --csv");
  EXPECT_NE(csv.status, 0) << "--csv is for one run's drops: " << csv.out;
}

// A study name with what JSON must escape, and a letter beyond ASCII, comes back unchanged from
// every JSON output that names it (control characters are refused in study names).
TEST(StoreOutputs, JsonCarriesAStudyNameThatNeedsEscapingUnchanged) {
  const auto dir = test_dir();
  const std::string name = R"(pile \"A\" \\ 2 Ångström)";  // as TOML text
  const std::string expected = "pile \"A\" \\ 2 Ångström";
  std::string study = tiny_study("x");
  study.replace(study.find("\"x\""), 3, "\"" + name + "\"");
  write_file(dir / "odd.toml", study);
  const Ran run = run_in(dir, "run odd.toml --db r.sqlite -q --json");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(one_object(run.out)["study"], expected) << run.out;
  const Ran status = run_in(dir, "status r.sqlite --json");
  ASSERT_EQ(status.status, 0) << status.err;
  EXPECT_EQ(one_object(status.out)["studies"][0]["study"], expected) << status.out;
  const Ran check = run_in(dir, "check odd.toml --db r.sqlite --json");
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(one_object(check.out)["study"], expected) << check.out;
  const Ran query = run_in(dir, "query r.sqlite 'SELECT name FROM studies' --json");
  ASSERT_EQ(query.status, 0) << query.err;
  const Json rows = Json::parse(query.out, nullptr, false);
  ASSERT_TRUE(rows.is_array()) << query.out;
  EXPECT_EQ(rows[0]["name"], expected) << query.out;
}

TEST(StoreOutputs, AnEmptyRunIdIsRefusedNotTakenForTheSummary) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q").status, 0);
  const Ran r = run_in(dir, "status r.sqlite --run ''");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not an empty string"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(StoreOutputs, MergeSummarisesAsJsonAndExportMakesItsFolder) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  for (const std::string shard : {"0", "1"})
    ASSERT_EQ(
        run_in(dir, "run tiny.toml -q --db s" + shard + ".sqlite --shard " + shard + "/2").status,
        0);
  const Ran merge = run_in(dir, "merge merged/all.sqlite s0.sqlite s1.sqlite --json");
  ASSERT_EQ(merge.status, 0) << merge.err;
  const Json stats = one_object(merge.out);
  EXPECT_EQ(stats, (Json{{"output", "merged/all.sqlite"},
                         {"shards", 2},
                         {"runs_added", 2},
                         {"runs_finished", 2},
                         {"runs_failed", 0}}))
      << merge.out;
  EXPECT_EQ(keys(stats), (std::vector<std::string>{"output", "shards", "runs_added",
                                                   "runs_finished", "runs_failed"}));

  const Ran exported = run_in(dir, "export merged/all.sqlite drops -o csv/new/drops.csv");
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_EQ(read_file(dir / "csv/new/drops.csv").rfind("run_id,", 0), 0u);
}

TEST(StoreOutputs, SnapshotWritesParticleDumps) {
  const auto dir = test_dir();
  std::string study = tiny_study("snap");
  study.replace(study.find("[scene]"), 7, "snapshots = [2]\n[scene]");
  write_file(dir / "snap.toml", study);
  ASSERT_EQ(run_in(dir, "run snap.toml --db r.sqlite -q").status, 0);
  const Ran id = run_in(dir, "query r.sqlite 'SELECT id FROM runs' --csv");
  const std::string run = id.out.substr(id.out.find('\n') + 1, 8);
  const Ran r = run_in(dir, "snapshot r.sqlite --run " + run + " --drop 2 -o pile.xyz");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(dir / "pile.xyz").find("drop=2"), std::string::npos);
}

TEST(StoreOutputs, BenchWritesNullForAFigureItDidNotMeasure) {
  const Ran r = run_in(test_dir(), "bench --disks 50 --steps 20 --steps2 0 --no-heap --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(R"("lammps_disk_steps_per_s": null, "ratio": null)"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace sandpile::cli::testing
