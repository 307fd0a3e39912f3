// Machine-readable summaries of the store commands (one JSON document on stdout, prose on
// stderr), output folders made on demand, and the benchmark's missing figures as null.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

// Whole-document shape checks without a JSON library: the test must not pass by accident on a
// prefix, so the document must also end where it should.
void expect_one_object(const std::string& json) {
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json.front(), '{') << json;
  EXPECT_EQ(json.substr(json.find_last_not_of('\n')), "}\n")
      << "the object ends the output: " << json;
}

TEST(StoreOutputs, RunAndStatusSummariseAsJson) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  const Ran run = run_in(dir, "run tiny.toml --db results/today/r.sqlite --threads 1 -q --json");
  ASSERT_EQ(run.status, 0) << run.err;
  expect_one_object(run.out);
  EXPECT_NE(run.out.find(R"("study": "tiny")"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(R"("finished": 2)"), std::string::npos) << run.out;
  EXPECT_NE(
      run.out.find(R"("after": {"done": 2, "failed": 0, "pending": 0, "running": 0, "total": 2})"),
      std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find(R"("all_done": true)"), std::string::npos) << run.out;
  ASSERT_TRUE(std::filesystem::exists(dir / "results/today/r.sqlite"));

  const Ran status = run_in(dir, "status results/today/r.sqlite --json");
  ASSERT_EQ(status.status, 0) << status.err;
  expect_one_object(status.out);
  EXPECT_NE(status.out.find(R"("store": "results/today/r.sqlite")"), std::string::npos);
  EXPECT_NE(status.out.find(R"("study": "tiny")"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find(R"("failed_runs": [])"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find(R"("running_runs": [])"), std::string::npos) << status.out;

  const Ran csv = run_in(dir, "status results/today/r.sqlite --csv");
  EXPECT_NE(csv.status, 0) << "--csv is for one run's drops: " << csv.out;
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
  expect_one_object(merge.out);
  EXPECT_NE(merge.out.find(R"("shards": 2, "runs_added": 2, "runs_finished": 2)"),
            std::string::npos)
      << merge.out;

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
