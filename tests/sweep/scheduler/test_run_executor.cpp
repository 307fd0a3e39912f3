// One run in-process: stopped and resumed from its checkpoint, it gives the same records as a
// run that was never stopped; an unstable run ends failed with the reason.
#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "memory_sink.hpp"
#include "scheduler_test_support.hpp"
#include "sweep/scheduler/run_checkpoint.hpp"
#include "sweep/scheduler/run_executor.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::scheduler {
namespace {

using test::MemorySink;

// Every column but the wall-clock one, bit for bit.
void expect_same_drops(const std::vector<DropRecord>& a, const std::vector<DropRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (const DropColumn& column : drop_columns) {
      if (column.name == "wall_s") continue;
      std::visit(
          [&](auto member) {
            EXPECT_EQ(std::memcmp(&(a[k].*member), &(b[k].*member), sizeof(a[k].*member)), 0)
                << "drop " << k + 1 << " column " << column.name;
          },
          column.member);
    }
  }
}

sweep::Study small_study(const std::string& extra = "") {
  return sweep::load_study_text(test::small_study_text("executor", extra), "executor.toml");
}

TEST(RunExecutor, StoppedAndResumedRunEqualsAnUninterruptedOne) {
  const sweep::Study study = small_study();
  const sweep::RunPlan& plan = study.runs.front();
  const ExecutorOptions options{0, {4}};  // checkpoints only when stopped

  MemorySink whole_sink;
  const RunOutcome whole =
      execute_run(plan, options, std::nullopt, whole_sink, [] { return false; });
  ASSERT_EQ(whole.kind, OutcomeKind::finished) << whole.reason;
  ASSERT_EQ(static_cast<std::int64_t>(whole.drops.size()), plan.scene.drop.grains);
  EXPECT_EQ(whole_sink.checkpoints, 0);

  // Stop after 3 drops, then after 4 more, then run to the end: three sessions.
  std::vector<std::byte> state;
  std::vector<std::int64_t> stopped_at;
  for (const std::int64_t stop_after : {3, 4, 1000}) {
    MemorySink sink;
    std::optional<std::span<const std::byte>> resume;
    if (!state.empty()) resume = state;
    // Counted in drops made: the stop is asked inside the drops too.
    const RunOutcome part =
        execute_run(plan, options, resume, sink, [&] { return sink.new_drops >= stop_after; });
    if (part.kind == OutcomeKind::interrupted) {
      ASSERT_EQ(sink.checkpoints, 1);
      stopped_at.push_back(sink.checkpoint_drop);
      state = sink.checkpoint;
      continue;
    }
    ASSERT_EQ(part.kind, OutcomeKind::finished) << part.reason;
    EXPECT_EQ(sink.resumed, 7);
    expect_same_drops(part.drops, whole.drops);
    ASSERT_EQ(part.results.size(), whole.results.size());
    for (std::size_t k = 0; k < part.results.size(); ++k) {
      EXPECT_EQ(std::memcmp(&part.results[k].value, &whole.results[k].value, sizeof(double)), 0)
          << part.results[k].name;
    }
  }
  EXPECT_EQ(stopped_at, (std::vector<std::int64_t>{3, 7}));
}

// Stopped inside its drops again and again (the third ask of each session says stop: the
// first comes before the drop, the others from inside it every 10 ms), the run resumes each
// drop where it stood and ends with the records of a run never stopped.
TEST(RunExecutor, ARunStoppedInsideItsDropsAndResumedEqualsAnUninterruptedOne) {
  std::string text = test::small_study_text("inside", "", 6);
  const std::string cap = "max_time = 0.05";
  text.replace(text.find(cap), cap.size(), "max_time = 0.2");  // drops of tens of ms
  const sweep::Study study = sweep::load_study_text(text, "inside.toml");
  const sweep::RunPlan& plan = study.runs.front();
  const ExecutorOptions options{0, {4}};
  MemorySink whole_sink;
  const RunOutcome whole =
      execute_run(plan, options, std::nullopt, whole_sink, [] { return false; });
  ASSERT_EQ(whole.kind, OutcomeKind::finished) << whole.reason;

  std::vector<std::byte> state;
  std::map<std::int64_t, PileSnapshot> snapshots;
  int sessions = 0, inside = 0;
  for (; sessions < 1000; ++sessions) {
    MemorySink sink;
    int asks = 0;
    std::optional<std::span<const std::byte>> resume;
    if (!state.empty()) resume = state;
    // The stop is asked every 10 ms inside a drop: sessions of ~30 ms at first, growing so that
    // a slow build (the sanitizers) still ends the run.
    const int asks_per_session = 3 + sessions / 10;
    const RunOutcome part =
        execute_run(plan, options, resume, sink, [&] { return ++asks >= asks_per_session; });
    snapshots.insert(sink.snapshots.begin(), sink.snapshots.end());
    if (part.kind == OutcomeKind::interrupted) {
      if (sink.checkpoints == 0) continue;  // stopped before it moved: the state stands
      state = sink.checkpoint;
      const RunCheckpoint saved = decode_checkpoint(state);
      EXPECT_EQ(static_cast<std::int64_t>(saved.drops.size()), sink.checkpoint_drop);
      if (saved.centres_before) ++inside;
      continue;
    }
    ASSERT_EQ(part.kind, OutcomeKind::finished) << part.reason;
    expect_same_drops(part.drops, whole.drops);
    ASSERT_EQ(part.results.size(), whole.results.size());
    for (std::size_t k = 0; k < part.results.size(); ++k) {
      EXPECT_EQ(std::memcmp(&part.results[k].value, &whole.results[k].value, sizeof(double)), 0)
          << part.results[k].name;
    }
    ASSERT_EQ(snapshots.count(4), 1u);
    EXPECT_EQ(snapshots.at(4).x_m, whole_sink.snapshots.at(4).x_m);
    EXPECT_EQ(snapshots.at(4).vy_m_s, whole_sink.snapshots.at(4).vy_m_s);
    break;
  }
  EXPECT_LT(sessions, 1000) << "the run never ended";
  EXPECT_GE(inside, 3) << sessions << " sessions";
}

TEST(RunExecutor, SnapshotAtARequestedDropEqualsTheUninterruptedOne) {
  const sweep::Study study = small_study();
  const sweep::RunPlan& plan = study.runs.back();
  const ExecutorOptions options{2, {4}};
  MemorySink whole_sink;
  execute_run(plan, options, std::nullopt, whole_sink, [] { return false; });
  MemorySink first;
  execute_run(plan, options, std::nullopt, first, [&] { return first.new_drops >= 2; });
  ASSERT_EQ(first.checkpoint_drop, 2);
  MemorySink second;
  execute_run(plan, options, std::span<const std::byte>(first.checkpoint), second,
              [] { return false; });
  ASSERT_EQ(second.snapshots.count(4), 1u);
  const PileSnapshot& a = whole_sink.snapshots.at(4);
  const PileSnapshot& b = second.snapshots.at(4);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.vy_m_s, b.vy_m_s);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.slope_lines.size(), b.slope_lines.size());
}

TEST(RunExecutor, UnstableRunEndsFailedWithTheInstabilityReason) {
  const sweep::Study study = small_study("\"guard.max_overlap\" = [1e-6]");
  MemorySink sink;
  const RunOutcome outcome =
      execute_run(study.runs.front(), {3, {}}, std::nullopt, sink, [] { return false; });
  EXPECT_EQ(outcome.kind, OutcomeKind::failed);
  EXPECT_NE(outcome.reason.find("instability"), std::string::npos) << outcome.reason;
  EXPECT_NE(outcome.reason.find("overlap"), std::string::npos) << outcome.reason;
}

TEST(RunExecutor, DamagedCheckpointFailsTheRunInsteadOfResumingWrongly) {
  const sweep::Study study = small_study();
  MemorySink first;
  execute_run(study.runs.front(), {0, {}}, std::nullopt, first,
              [&] { return first.new_drops >= 2; });
  std::vector<std::byte> damaged(first.checkpoint.begin(), first.checkpoint.end() - 8);
  MemorySink second;
  const RunOutcome outcome =
      execute_run(study.runs.front(), {0, {}}, std::span<const std::byte>(damaged), second,
                  [] { return false; });
  EXPECT_EQ(outcome.kind, OutcomeKind::failed);
  EXPECT_NE(outcome.reason.find("checkpoint"), std::string::npos) << outcome.reason;
}

}  // namespace
}  // namespace sandpile::scheduler
