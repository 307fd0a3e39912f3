// `sandpile submit --dry-run`, without Slurm: the scripts it would submit ask for the signal
// before the time limit, test `sandpile run`'s exit statuses by their current values, and a
// resubmission keeps the split of the shard stores already there.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scheduler_test_support.hpp"
#include "sweep/cli/exit_codes.hpp"

namespace sandpile::slurm::test {
namespace {

using scheduler::test::ProcessResult;
using scheduler::test::run_sandpile;
using scheduler::test::TempDir;
using scheduler::test::write_file;

struct SubmitDryRun : ::testing::Test {
  TempDir dir;
  std::filesystem::path study = write_file(dir / "small.toml", scheduler::test::small_study_text());
  std::filesystem::path db = dir / "results.sqlite";
};

TEST_F(SubmitDryRun, PrintsTheArrayAndMergeScriptsAndSubmitsNothing) {
  const ProcessResult r = run_sandpile(
      {"submit", study.string(), "--db", db.string(), "--time", "2:00:00", "--stop-before", "600",
       "--cpus-per-task", "2", "--partition", "long", "--sbatch-arg=--qos=big", "--dry-run"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string line :
       {"#SBATCH --array=0-2", "#SBATCH --signal=B:INT@600", "#SBATCH --time=2:00:00",
        "#SBATCH --cpus-per-task=2", "#SBATCH --partition=long", "#SBATCH --qos=big",
        "--shard \"$shard/$shards\"", "sbatch --parsable --array=0-2",
        "--dependency=afterany:<array job id>", "shard-*-of-0003.sqlite"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing from\n" << r.output;
  }
  const std::string statuses =
      "readonly all_done=" + std::to_string(cli::exit_code::ok) +
      " runs_failed=" + std::to_string(cli::exit_code::runs_failed) +
      " runs_incomplete=" + std::to_string(cli::exit_code::runs_incomplete) +
      " stopped_int=" + std::to_string(cli::exit_code::interrupted_by_sigint);
  EXPECT_NE(r.output.find(statuses), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(db));
  EXPECT_FALSE(std::filesystem::exists(dir / "results.slurm"));
}

TEST_F(SubmitDryRun, KeepsTheSplitOfTheShardStoresAlreadyThere) {
  std::filesystem::create_directories(dir / "results.slurm");
  const auto shard = dir / "results.slurm/shard-0001-of-0002.sqlite";
  ASSERT_EQ(run_sandpile({"run", study.string(), "--db", shard.string(), "--shard", "1/2"}, dir)
                .exit_code,
            0);
  const ProcessResult again =
      run_sandpile({"submit", study.string(), "--db", db.string(), "--dry-run"}, dir);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  // Shard 1 is done: only shard 0 is left to submit.
  EXPECT_NE(again.output.find("sbatch --parsable --array=0 "), std::string::npos) << again.output;
  const ProcessResult other = run_sandpile(
      {"submit", study.string(), "--db", db.string(), "--shards", "3", "--dry-run"}, dir);
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.output.find("split into 2 shards"), std::string::npos) << other.output;
}

}  // namespace
}  // namespace sandpile::slurm::test
