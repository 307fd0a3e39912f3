// What the local worker pool and the MPI farm share: the store, the study's plans by id, the
// progress counters, and the one place that turns a claim and an outcome into store writes.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "sweep/scheduler/lease_keeper.hpp"
#include "sweep/scheduler/progress.hpp"
#include "sweep/scheduler/run_executor.hpp"
#include "sweep/scheduler/scheduler.hpp"

namespace sandpile::scheduler {

class SweepContext {
 public:
  // Opens the store, refuses a study stored under its name with other content (throws
  // std::runtime_error saying what changed), registers the study (idempotent), resets failed
  // runs on --retry-failed and frees the runs of dead processes on this host.
  SweepContext(const sweep::Study& study, const SchedulerOptions& options);

  store::ResultStore& store() { return store_; }
  Progress& progress() { return progress_; }
  LeaseKeeper& leases() { return leases_; }
  const ExecutorOptions& executor_options() const { return executor_; }
  const SchedulerOptions& options() const { return options_; }
  const store::StatusCounts& before() const { return before_; }
  store::StatusCounts counts_in_scope();

  // The next run of the shard, with its plan. A run registered under the study's name but
  // missing from the current file cannot be run and is recorded failed, saying so.
  std::optional<std::pair<store::Claim, const sweep::RunPlan*>> claim(const std::string& owner);

  // finish_run, fail_run or release_run for the outcome; nothing when the lease was lost.
  void record(const store::Claim& claim, const std::string& owner, const RunOutcome& outcome,
              bool lease_lost);

  // This process's tally, for the summary.
  void tally(SweepSummary& summary);

 private:
  struct Scope {
    store::StatusCounts counts;
    ProgressCounts progress;
    std::map<std::string, RunWeight, std::less<>> weights;  // the open runs in scope
  };
  Scope prepare();
  bool in_scope(std::size_t position) const;

  const sweep::Study& study_;
  SchedulerOptions options_;
  ExecutorOptions executor_;
  store::ResultStore store_;
  std::map<std::string, const sweep::RunPlan*, std::less<>> plans_;
  Scope scope_;
  store::StatusCounts before_;
  Progress progress_;
  LeaseKeeper leases_;
  std::mutex tally_mutex_;
  std::int64_t finished_ = 0, failed_ = 0, interrupted_ = 0;
  double engine_s_ = 0;
};

}  // namespace sandpile::scheduler
