// `sandpile submit` against a real single-node Slurm cluster: the merged store of the job array
// equals a single-process run; tasks stopped by their time limit checkpoint (inside a drop too)
// and finish when submit runs again; a failed run is recorded failed and the merge still
// happens.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "scheduler_test_support.hpp"
#include "slurm_cluster.hpp"
#include "sweep/cli/exit_codes.hpp"

namespace sandpile::slurm::test {
namespace {

using scheduler::test::contents;
using scheduler::test::count;
using scheduler::test::first_difference;
using scheduler::test::ProcessResult;
using scheduler::test::run_sandpile;
using scheduler::test::TempDir;
using scheduler::test::write_file;

constexpr std::chrono::seconds job_timeout{150};

struct Submit : ::testing::Test {
  TempDir dir;
  std::optional<SlurmCluster> cluster;

  void SetUp() override {
    if (const auto missing = missing_slurm_programs()) {
      GTEST_SKIP() << "Slurm is not installed (missing " << *missing
                   << "); apt-get install slurmctld slurmd slurm-client munge";
    }
    cluster.emplace(dir / "cluster");
  }

  // The single-process sweep of the same study, to compare against.
  std::filesystem::path reference(const std::filesystem::path& study, int threads = 2) {
    const auto db = dir / ("reference-" + study.stem().string() + ".sqlite");
    const auto log = dir / ("reference-" + study.stem().string() + ".log");
    const ProcessResult r = scheduler::test::wait_for(
        scheduler::test::spawn(
            {"run", study.string(), "--db", db.string(), "--threads", std::to_string(threads)},
            log),
        log);
    EXPECT_TRUE(r.exit_code == cli::exit_code::ok || r.exit_code == cli::exit_code::runs_failed)
        << r.output;
    return db;
  }

  // `sandpile submit ARGS...`, then waits for the jobs it printed; returns its output.
  std::string submit_and_wait(const std::vector<std::string>& args) {
    std::vector<std::string> command{"submit"};
    command.insert(command.end(), args.begin(), args.end());
    const ProcessResult r = run_sandpile(command, dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    last_jobs = submitted_job_ids(r.output);
    if (!last_jobs.empty()) {
      EXPECT_TRUE(cluster->wait_for_jobs(last_jobs, job_timeout)) << r.output << cluster->logs();
    }
    return r.output;
  }

  std::string status(const std::filesystem::path& db) {
    const ProcessResult r = run_sandpile({"status", db.string()}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }

  std::vector<std::string> last_jobs;
};

std::string read_logs(const std::filesystem::path& folder) {
  std::string text;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path());
    text += "--- " + entry.path().filename().string() + "\n" +
            std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return text;
}

TEST_F(Submit, MergedStoreOfTheArrayEqualsTheSingleProcessRun) {
  const auto study = write_file(dir / "small.toml", scheduler::test::small_study_text());
  const auto db = dir / "results.sqlite";
  std::thread single([&] { reference(study); });
  const std::string out =
      submit_and_wait({study.string(), "--db", db.string(), "--shards", "3", "--time", "5"});
  single.join();
  ASSERT_EQ(last_jobs.size(), 2u) << out;
  const std::vector<JobRecord> jobs = cluster->records(last_jobs);
  ASSERT_EQ(jobs.size(), 4u) << out;  // three array tasks and the merge job
  for (const JobRecord& job : jobs) {
    EXPECT_EQ(job.state, "COMPLETED") << job.id << "\n" << read_logs(dir / "results.slurm/logs");
    EXPECT_EQ(job.exit_code, 0) << job.id;
  }
  EXPECT_EQ(first_difference(contents(dir / "reference-small.sqlite"), contents(db)), "");
  const std::string shown = status(db);
  EXPECT_NE(shown.find("shards of `sandpile submit`"), std::string::npos) << shown;
  EXPECT_NE(shown.find("3 of 3 started"), std::string::npos) << shown;
  // Run again, there is nothing left to do.
  EXPECT_NE(submit_and_wait({study.string(), "--db", db.string()}).find("nothing to submit"),
            std::string::npos);
}

// One job: rank 0 writes the store, the other rank runs; two ranks fit the test node's two
// cores.
TEST_F(Submit, FarmUnderSrunEqualsTheSingleProcessRun) {
#ifndef SANDPILE_MPI
  GTEST_SKIP() << "configured with SANDPILE_MPI=OFF: sandpile has no --mpi";
#endif
  const auto study = write_file(dir / "small.toml", scheduler::test::small_study_text());
  const auto db = dir / "results.sqlite";
  std::thread single([&] { reference(study); });
  const std::string out = submit_and_wait(
      {study.string(), "--db", db.string(), "--mpi", "--ntasks", "2", "--time", "5"});
  single.join();
  ASSERT_EQ(last_jobs.size(), 1u) << out;
  for (const JobRecord& job : cluster->records(last_jobs)) {
    EXPECT_EQ(job.state, "COMPLETED") << read_logs(dir / "results.slurm/logs");
    EXPECT_EQ(job.exit_code, 0);
  }
  EXPECT_EQ(first_difference(contents(dir / "reference-small.sqlite"), contents(db)), "");
}

// Runs of 40 grains, as many as make about a minute of one core on this machine: longer than
// the time before Slurm's signal, which came 20-29 s into a one-minute limit on the test
// cluster whatever the lead asked for (slurmctld checks time limits periodically). A fixed
// count does not do: four runs took a minute on one machine and 11 s on another, which then
// finished before any signal.
std::string long_study_text(int seeds) {
  return R"(# a study longer than its time limit
[study]
name = "long"
checkpoint_every = 5

[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform"]
integrator = "gear6"

[grain]
L = 3e-3
L_over_r = 4
spread = 0.1

[drop]
grains = 40
height = 2e-3
max_time = 0.05

[sweep]
mode = "grid"
seeds = { count = )" +
         std::to_string(seeds) + R"(, base = 1 }
)";
}

// The seed count that makes long_study_text about `target` of one core, from one run timed.
int seeds_for(const TempDir& dir, std::chrono::seconds target) {
  const auto study = write_file(dir / "calibrate.toml", long_study_text(1));
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r = run_sandpile(
      {"run", study.string(), "--db", (dir / "calibrate.sqlite").string(), "--threads", "1"}, dir);
  const std::chrono::duration<double> one = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.exit_code, cli::exit_code::ok) << r.output;
  return std::clamp(static_cast<int>(std::ceil(target.count() / one.count())), 4, 64);
}

TEST_F(Submit, TasksStoppedByTheirTimeLimitFinishWhenSubmittedAgain) {
  const int seeds = seeds_for(dir, std::chrono::seconds(60));
  const auto study = write_file(dir / "long.toml", long_study_text(seeds));
  const auto db = dir / "results.sqlite";
  std::thread single([&] { reference(study, 1); });
  bool stopped = false;
  int submissions = 0;
  for (; submissions < 20; ++submissions) {
    const std::string out = submit_and_wait({study.string(), "--db", db.string(), "--shards", "1",
                                             "--time", "1", "--stop-before", "10"});
    if (out.find("nothing to submit") != std::string::npos) break;
    ASSERT_EQ(last_jobs.size(), 2u) << out;
    for (const JobRecord& job : cluster->records(last_jobs)) {
      if (job.id == last_jobs[1]) {
        EXPECT_EQ(job.state, "COMPLETED") << "the merge job";
        continue;
      }
      // Signalled before the limit, the task checkpoints and ends by itself.
      EXPECT_NE(job.state, "TIMEOUT") << job.id << "\n" << read_logs(dir / "results.slurm/logs");
      if (job.exit_code == cli::exit_code::interrupted_by_sigint) {
        stopped = true;
        // Merged, the stopped round leaves runs to do (pending, from their checkpoints).
        EXPECT_LT(count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), seeds);
      } else {
        EXPECT_EQ(job.exit_code, cli::exit_code::ok) << job.id;
      }
    }
  }
  single.join();
  EXPECT_TRUE(stopped) << "no task was stopped by its time limit\n"
                       << read_logs(dir / "results.slurm/logs");
  EXPECT_GE(submissions, 2);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), seeds);
  EXPECT_EQ(first_difference(contents(dir / "reference-long.sqlite"), contents(db)), "");
}

// One run of one drop longer than the time before Slurm's signal (20-29 s into the one-minute
// limit, above): the signal comes inside the drop. The task checkpoints the drop where it stands
// and exits 130 by itself (not TIMEOUT, the drop not lost); submitted again, the run continues
// that drop and ends as the single-process run does, bit for bit.
std::string long_drop_study_text(double dt_s) {
  return fmt::format(R"(# one drop longer than the time before the signal
[study]
name = "onedrop"

[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform"]
dt = {:.3e}

[grain]
L = 3e-3
L_over_r = 4

[drop]
grains = 1
height = 2e-3
max_time = 0.05
v_rest = 1e-12

[sweep]
seeds = {{ count = 1, base = 1 }}
)",
                     dt_s);
}

// The step that makes the drop of long_drop_study_text about `target` of one core, from one
// drop of 500,000 steps timed.
double dt_for(const TempDir& dir, std::chrono::seconds target) {
  const double dt = 1e-7;
  const auto study = write_file(dir / "calibrate-drop.toml", long_drop_study_text(dt));
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r =
      run_sandpile({"run", study.string(), "--db", (dir / "calibrate-drop.sqlite").string(),
                    "--threads", "1", "--force"},
                   dir);
  const std::chrono::duration<double> one = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.exit_code, cli::exit_code::ok) << r.output;
  return std::clamp(dt * one.count() / static_cast<double>(target.count()), 1e-10, 1e-7);
}

TEST_F(Submit, ATaskSignalledInsideADropCheckpointsItAndTheRunEndsAsIfNeverStopped) {
  const auto study =
      write_file(dir / "onedrop.toml", long_drop_study_text(dt_for(dir, std::chrono::seconds(90))));
  const auto db = dir / "results.sqlite";
  std::thread single([&] { reference(study, 1); });
  int stopped = 0;
  int submissions = 0;
  for (; submissions < 10; ++submissions) {
    const std::string out = submit_and_wait({study.string(), "--db", db.string(), "--shards", "1",
                                             "--time", "1", "--stop-before", "10"});
    if (out.find("nothing to submit") != std::string::npos) break;
    ASSERT_EQ(last_jobs.size(), 2u) << out;
    for (const JobRecord& job : cluster->records(last_jobs)) {
      if (job.id == last_jobs[1]) continue;
      EXPECT_NE(job.state, "TIMEOUT") << job.id << "\n" << read_logs(dir / "results.slurm/logs");
      if (job.exit_code != cli::exit_code::interrupted_by_sigint) {
        EXPECT_EQ(job.exit_code, cli::exit_code::ok) << job.id;
        continue;
      }
      ++stopped;
      // The only drop had not ended: the checkpoint is the one taken inside it.
      EXPECT_EQ(count(db, "SELECT count(*) FROM drops"), 0);
      EXPECT_EQ(count(db, "SELECT count(*) FROM checkpoints WHERE \"drop\" = 0"), 1);
    }
  }
  single.join();
  EXPECT_GE(stopped, 1) << "no task was signalled inside its drop\n"
                        << read_logs(dir / "results.slurm/logs");
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), 1);
  EXPECT_EQ(first_difference(contents(dir / "reference-onedrop.sqlite"), contents(db)), "");
}

TEST_F(Submit, AFailedRunIsRecordedFailedAndTheMergeStillHappens) {
  // An overlap guard of 1e-6 of a radius trips as soon as grains touch: those runs end
  // unstable in the middle of their drops.
  const auto study = write_file(
      dir / "unstable.toml",
      scheduler::test::small_study_text("unstable", "\"guard.max_overlap\" = [0.5, 1e-6]"));
  const auto db = dir / "results.sqlite";
  std::thread single([&] { reference(study); });
  const std::string out =
      submit_and_wait({study.string(), "--db", db.string(), "--shards", "2", "--time", "5"});
  single.join();
  ASSERT_EQ(last_jobs.size(), 2u) << out;
  int failed_tasks = 0;
  for (const JobRecord& job : cluster->records(last_jobs)) {
    if (job.id == last_jobs[1]) {
      EXPECT_EQ(job.state, "COMPLETED") << "the merge job";
      EXPECT_EQ(job.exit_code, 0);
    } else if (job.exit_code == cli::exit_code::runs_failed) {
      EXPECT_EQ(job.state, "FAILED") << job.id;
      ++failed_tasks;
    }
  }
  EXPECT_GE(failed_tasks, 1) << read_logs(dir / "results.slurm/logs");
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'failed'"), 6);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), 6);
  EXPECT_EQ(first_difference(contents(dir / "reference-unstable.sqlite"), contents(db)), "");
  const std::string shown = status(db);
  EXPECT_NE(shown.find("failed runs"), std::string::npos) << shown;
  for (const std::string& id :
       scheduler::test::rows(db, "SELECT id FROM runs WHERE status = 'failed' ORDER BY id")) {
    EXPECT_NE(shown.find(id), std::string::npos) << id << " missing from\n" << shown;
  }
  EXPECT_NE(shown.find("instability"), std::string::npos) << shown;
}

}  // namespace
}  // namespace sandpile::slurm::test
