// SIGINT in the middle of a long drop (issue 35): `run` checkpoints the drop where it stands and
// exits within 2 s with 130, whatever the step; stopped twice and resumed, the run's drops and
// results equal those of a run never stopped, bit for bit.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>
#include <thread>

#include "scheduler_test_support.hpp"

namespace sandpile::scheduler::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// One run of 2 grains whose drops are 10 million steps each (dt of 20 ns, capped at 0.2 s of
// simulated time): seconds apiece on a free core, so a signal a moment after the claim lands
// inside the first drop.
std::string long_drop_study() {
  return R"(# drops far longer than the time a stop may take
[study]
name = "long-drop"
[scene]
model = "composite"
effects = ["gravity", "contact", "springs", "platform"]
dt = 2e-8
[grain]
L = 3e-3
L_over_r = 4
[drop]
grains = 2
height = 2e-3
max_time = 0.2
[sweep]
seeds = { count = 1, base = 1 }
)";
}

struct StopInsideADrop : ::testing::Test {
  TempDir dir;
  std::filesystem::path study = write_file(dir / "long.toml", long_drop_study());
  std::filesystem::path log = dir / "run.log";

  std::vector<std::string> args(const std::filesystem::path& db) const {
    return {"run", study.string(), "--db", db.string(), "--threads", "1", "-q"};
  }

  bool claimed(const std::filesystem::path& db) const {
    try {
      return std::filesystem::exists(db) &&
             count(db, "SELECT count(*) FROM runs WHERE status = 'running'") == 1;
    } catch (const std::exception&) {
      return false;  // not yet a store
    }
  }

  // Starts the run, sends SIGINT `after` the run is claimed, and returns how long the process
  // took to exit after the signal (negative if it ended before the signal).
  double stop_after(const std::filesystem::path& db, std::chrono::milliseconds after,
                    ProcessResult& result) {
    const pid_t pid = spawn(args(db), log);
    const auto deadline = Clock::now() + 300s;
    while (!claimed(db)) {
      if (has_exited(pid, result, log)) return -1;
      if (Clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        wait_for(pid, log);
        ADD_FAILURE() << "the run was never claimed";
        return -1;
      }
      std::this_thread::sleep_for(2ms);
    }
    std::this_thread::sleep_for(after);
    const auto signalled = Clock::now();
    ::kill(pid, SIGINT);
    result = wait_for(pid, log);
    return std::chrono::duration<double>(Clock::now() - signalled).count();
  }
};

TEST_F(StopInsideADrop, ExitsWithinTwoSecondsAndTheResumedRunEqualsOneNeverStopped) {
  const auto reference = dir / "reference.sqlite";
  ASSERT_EQ(run_sandpile(args(reference), dir).exit_code, 0);
  const auto db = dir / "stopped.sqlite";

  // Two stops, each inside a drop: the checkpoint then holds the drop under way, so its drop
  // count is that of the drops completed before it (0 for the first drop).
  for (int stop = 0; stop < 2; ++stop) {
    ProcessResult result;
    const double took = stop_after(db, 300ms, result);
    ASSERT_GE(took, 0) << "the run ended before the signal\n" << result.output;
    EXPECT_LT(took, 2.0) << result.output;
    EXPECT_EQ(result.exit_code, 128 + SIGINT) << result.output;
    EXPECT_NE(result.output.find("checkpointing each run where it stands"), std::string::npos)
        << result.output;
    EXPECT_EQ(count(db, "SELECT count(*) FROM runs WHERE status = 'pending'"), 1);
    ASSERT_EQ(count(db, "SELECT count(*) FROM checkpoints"), 1) << result.output;
    // No drop had ended when the first stop came, so no checkpoint at a drop's end exists.
    if (stop == 0) {
      EXPECT_EQ(count(db, "SELECT \"drop\" FROM checkpoints"), 0);
    }
  }
  EXPECT_LT(count(db, "SELECT count(*) FROM drops"), 2);

  const ProcessResult resumed = run_sandpile(args(db), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(first_difference(contents(reference), contents(db)), "");
  EXPECT_EQ(count(db, "SELECT count(*) FROM drops"), 2);
  // The drops were the simulation's full length, as in the reference.
  EXPECT_EQ(count(db, "SELECT sum(steps) FROM drops"),
            count(reference, "SELECT sum(steps) FROM drops"));
  EXPECT_GT(count(db, "SELECT sum(steps) FROM drops"), 19'000'000);
}

}  // namespace
}  // namespace sandpile::scheduler::test
