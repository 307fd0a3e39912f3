// A sweep killed with SIGKILL at several moments, or stopped with SIGINT, and resumed by the
// same command ends with the same rows as a sweep that was never interrupted.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "scheduler_test_support.hpp"

namespace sandpile::scheduler::test {
namespace {

using namespace std::chrono_literals;

struct Progress {
  std::int64_t done = 0, checkpoints = 0, drops_checkpointed = 0;
  std::int64_t early_checkpoints = 0;  // of running runs with at least 4 drops to go
};

Progress progress_of(const std::filesystem::path& db) {
  if (!std::filesystem::exists(db)) return {};
  try {
    const auto row = rows(db,
                          "SELECT (SELECT count(*) FROM runs WHERE status = 'done'), "
                          "(SELECT count(*) FROM checkpoints), "
                          "(SELECT coalesce(sum(\"drop\"), 0) FROM checkpoints), "
                          "(SELECT count(*) FROM checkpoints c JOIN runs r ON r.id = c.run_id "
                          " WHERE r.status = 'running' AND c.\"drop\" <= 6)");
    Progress p;
    std::sscanf(row.at(0).c_str(), "%ld|%ld|%ld|%ld", &p.done, &p.checkpoints,
                &p.drops_checkpointed, &p.early_checkpoints);
    return p;
  } catch (const std::exception&) {
    return {};  // not yet a store: the process is still creating it
  }
}

// The data lines of `status --run ... --csv`, each without its wall_s field (the one column a
// repeated run does not reproduce); the line on stderr that shares the output is skipped.
std::vector<std::string> drop_lines(const std::string& output) {
  std::istringstream in(output);
  std::string line;
  std::vector<std::string> header, lines;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream f(line);
    for (std::string field; std::getline(f, field, ',');) fields.push_back(field);
    if (fields.empty()) continue;
    if (fields.front() == "drop") {
      header = fields;
      continue;
    }
    if (header.empty() || fields.size() != header.size()) continue;
    std::string kept;
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (header[k] != "wall_s") kept += fields[k] + ",";
    lines.push_back(kept);
  }
  return lines;
}

struct KillResume : ::testing::Test {
  TempDir dir;
  std::filesystem::path study = write_file(dir / "small.toml", small_study_text());
  std::filesystem::path log = dir / "run.log";

  std::vector<std::string> args(const std::filesystem::path& db) const {
    return {"run", study.string(), "--db", db.string(), "--threads", "2"};
  }

  // Starts a sweep and sends `signal` once `ready` holds for its database; false when the
  // sweep ended first. The deadline only catches a sweep that hangs: under the sanitizer on a
  // loaded machine a run of this study takes minutes.
  bool interrupt_when(const std::filesystem::path& db, int signal,
                      const std::function<bool(const Progress&)>& ready, ProcessResult& result) {
    const pid_t pid = spawn(args(db), log);
    const auto deadline = std::chrono::steady_clock::now() + 900s;
    while (std::chrono::steady_clock::now() < deadline) {
      if (has_exited(pid, result, log)) return false;
      if (ready(progress_of(db))) {
        ::kill(pid, signal);
        result = wait_for(pid, log);
        return true;
      }
      std::this_thread::sleep_for(2ms);
    }
    ::kill(pid, SIGKILL);
    wait_for(pid, log);
    ADD_FAILURE() << "the sweep neither progressed nor ended";
    return false;
  }
};

TEST_F(KillResume, KilledSeveralTimesAndResumedEqualsAnUninterruptedSweep) {
  const auto reference = dir / "reference.sqlite";
  ASSERT_EQ(run_sandpile(args(reference), dir).exit_code, 0);
  const auto db = dir / "killed.sqlite";

  // Moments: at start-up (while the file is being created), right after the first
  // checkpoint, in the middle of a later run, and after two more runs were done.
  const std::vector<std::function<bool(const Progress&)>> moments{
      [started = std::chrono::steady_clock::now()](const Progress&) {
        return std::chrono::steady_clock::now() - started > 30ms;
      },
      [](const Progress& p) { return p.checkpoints >= 1; },
      [](const Progress& p) { return p.done >= 1 && p.drops_checkpointed >= 6; },
      [](const Progress& p) { return p.done >= 4; },
  };
  int killed_mid_way = 0;
  for (const auto& moment : moments) {
    ProcessResult result;
    if (interrupt_when(db, SIGKILL, moment, result)) {
      EXPECT_EQ(result.signal, SIGKILL) << result.output;
      if (progress_of(db).done < 6) ++killed_mid_way;
    }
  }
  EXPECT_GE(killed_mid_way, 3) << "the study ran too fast to be killed mid-way";
  EXPECT_LT(progress_of(db).done, 6);

  const ProcessResult resumed = run_sandpile(args(db), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(first_difference(contents(reference), contents(db)), "");
  // Killed runs were claimed again, so some run needed more than one attempt.
  EXPECT_GT(count(db, "SELECT max(attempts) FROM runs"), 1);
}

// A sweep of 20-drop runs, run whole into `reference` and stopped with SIGINT into `db` once
// one run is done and another has checkpointed at drop 6 or before. With 20 drops that run is
// still running when the signal arrives, even on a loaded machine; with 10 it sometimes ended
// first.
struct SigintStop : KillResume {
  std::filesystem::path reference = dir / "reference.sqlite";
  std::filesystem::path db = dir / "stopped.sqlite";
  ProcessResult result;

  virtual std::string study_text() const { return small_study_text("longer", "", 20); }

  void SetUp() override {
    study = write_file(dir / "longer.toml", study_text());
    ASSERT_EQ(run_sandpile(args(reference), dir).exit_code, 0);
    ASSERT_TRUE(interrupt_when(
        db, SIGINT, [](const Progress& p) { return p.done >= 1 && p.early_checkpoints >= 1; },
        result));
  }

  // The run the stop left with the earliest checkpoint (a cut drop is not its last), and its
  // drops so far; an empty id when there is none.
  std::pair<std::string, long> checkpointed_run() const {
    const auto found =
        rows(db,
             "SELECT c.run_id, c.\"drop\" FROM checkpoints c JOIN runs r "
             "ON r.id = c.run_id WHERE r.status = 'pending' ORDER BY c.\"drop\" LIMIT 1");
    if (found.size() != 1) return {"", 0};
    const std::string run = found.front().substr(0, found.front().find('|'));
    return {run, std::stol(found.front().substr(run.size() + 1))};
  }
};

TEST_F(SigintStop, CheckpointsExitsCleanlyAndResumes) {
  EXPECT_EQ(result.exit_code, 128 + SIGINT) << result.output;
  EXPECT_NE(result.output.find("checkpointing"), std::string::npos) << result.output;
  // Nothing left running: the interrupted runs were checkpointed and released.
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'running'"), 0);
  // A run with drops to go when the signal came finished its drop and checkpointed.
  EXPECT_GE(count(db, "SELECT count(*) FROM checkpoints"), 1) << result.output;
  EXPECT_LT(count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), 6);

  const ProcessResult resumed = run_sandpile(args(db), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(first_difference(contents(reference), contents(db)), "");
}

// Until a run ends its drops travel in its checkpoint. `status --run` shows them there, and they
// are the first drops of the same run in a sweep that was never interrupted.
TEST_F(SigintStop, StatusShowsTheDropsAnInterruptedRunHasCheckpointed) {
  const auto [run, drops] = checkpointed_run();
  ASSERT_FALSE(run.empty()) << result.output;

  const ProcessResult so_far =
      run_sandpile({"status", db.string(), "--run", run.substr(0, 10), "--csv"}, dir);
  ASSERT_EQ(so_far.exit_code, 0) << so_far.output;
  EXPECT_NE(so_far.output.find("from its latest checkpoint"), std::string::npos) << so_far.output;
  const ProcessResult whole =
      run_sandpile({"status", reference.string(), "--run", run, "--csv"}, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto partial = drop_lines(so_far.output);
  const auto complete = drop_lines(whole.output);
  ASSERT_EQ(static_cast<long>(partial.size()), drops) << so_far.output;
  ASSERT_EQ(complete.size(), 20u) << whole.output;
  for (long k = 0; k < drops; ++k) EXPECT_EQ(partial[k], complete[k]) << "drop " << k + 1;

  // A run never started has nothing to show, and says so.
  const auto untouched = rows(db,
                              "SELECT id FROM runs WHERE status = 'pending' AND id NOT IN "
                              "(SELECT run_id FROM checkpoints) LIMIT 1");
  ASSERT_EQ(untouched.size(), 1u);
  const ProcessResult none = run_sandpile({"status", db.string(), "--run", untouched.front()}, dir);
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("has no drops yet"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find(untouched.front()), std::string::npos) << none.output;
  // --csv belongs to --run.
  EXPECT_NE(run_sandpile({"status", db.string(), "--csv"}, dir).exit_code, 0);
}

// The same stop, of a study whose scene has sleeping: a heap `bench --sleeping-from` can take.
struct SigintStopWithSleeping : SigintStop {
  std::string study_text() const override {
    std::string text = SigintStop::study_text();
    const std::string platform = "\"platform\"]";
    text.replace(text.find(platform), platform.size(), "\"platform\", \"sleeping\"]");
    return text;
  }
};

// `bench --sleeping-from` continues the heap of an interrupted run from its checkpoint, with
// the run's own scene (a drop the stop cut is finished first): the compared drop with sleeping
// is the drop the uninterrupted run made next. The store is only read.
TEST_F(SigintStopWithSleeping, BenchSleepingFromContinuesTheHeapOfTheCheckpoint) {
  const auto [run, checkpointed] = checkpointed_run();
  ASSERT_FALSE(run.empty()) << result.output;
  const auto before = file_bytes(db);

  const ProcessResult bench = run_sandpile({"bench", "--sleeping-from", db.string(), "--run",
                                            run.substr(0, 10), "--compare-drops", "1", "--json"},
                                           dir);
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  const std::string& out = bench.output;
  // A run stopped inside a drop has that drop finished first: the heap has one grain more.
  const bool inside = out.find("was stopped inside drop") != std::string::npos;
  const long drops = checkpointed + (inside ? 1 : 0);
  EXPECT_NE(out.find(fmt::format("\"grains\": {},", drops)), std::string::npos) << out;
  EXPECT_NE(out.find(fmt::format("\"disks\": {},", 5 * drops)), std::string::npos) << out;
  EXPECT_NE(out.find(fmt::format("\"from_run\": \"{}\"", run)), std::string::npos) << out;
  EXPECT_NE(out.find("\"grow_mean_awake_disks\": null"), std::string::npos) << out;
  const auto next = rows(reference, fmt::format("SELECT printf('%.3f', slope_deg) FROM drops "
                                                "WHERE run_id = '{}' AND \"drop\" = {}",
                                                run, drops + 1));
  ASSERT_EQ(next.size(), 1u);
  EXPECT_NE(out.find(fmt::format("\"sleeping_slope_deg\": {},", next.front())), std::string::npos)
      << "drop " << drops + 1 << " of the uninterrupted run has slope " << next.front() << "\n"
      << out;
  EXPECT_EQ(file_bytes(db), before);

  // A run that ended keeps no checkpoint, and one never started has none: both are refused,
  // naming the store and the run.
  for (const char* status : {"done", "pending"}) {
    const auto id = rows(db, fmt::format("SELECT id FROM runs WHERE status = '{}' AND id NOT IN "
                                         "(SELECT run_id FROM checkpoints) LIMIT 1",
                                         status));
    ASSERT_EQ(id.size(), 1u) << status;
    const ProcessResult refused = run_sandpile(
        {"bench", "--sleeping-from", db.string(), "--run", id.front(), "--compare-drops", "1"},
        dir);
    EXPECT_NE(refused.exit_code, 0) << refused.output;
    EXPECT_NE(refused.output.find("has no checkpoint"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find(id.front()), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find(db.string()), std::string::npos) << refused.output;
  }
  EXPECT_NE(run_sandpile({"bench", "--sleeping-from", db.string(), "--run", "zzz"}, dir).exit_code,
            0);
  // --run belongs to --sleeping-from, and --compare-drops to a heap.
  EXPECT_NE(run_sandpile({"bench", "--sleeping-from", db.string()}, dir).exit_code, 0);
  EXPECT_NE(run_sandpile({"bench", "--compare-drops", "2"}, dir).exit_code, 0);
}

// A heap grown without sleeping cannot be continued with it (its checkpoint holds no sleep
// state), and says so.
TEST_F(SigintStop, BenchSleepingFromRefusesAHeapGrownWithoutSleeping) {
  const auto checkpointed = rows(db, "SELECT run_id FROM checkpoints LIMIT 1");
  ASSERT_EQ(checkpointed.size(), 1u) << result.output;
  const ProcessResult refused = run_sandpile({"bench", "--sleeping-from", db.string(), "--run",
                                              checkpointed.front(), "--compare-drops", "1"},
                                             dir);
  EXPECT_NE(refused.exit_code, 0) << refused.output;
  EXPECT_NE(refused.output.find("grew without sleeping"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find(checkpointed.front()), std::string::npos) << refused.output;
}

}  // namespace
}  // namespace sandpile::scheduler::test
