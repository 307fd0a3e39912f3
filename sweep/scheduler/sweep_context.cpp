// Setting up a sweep in its store, claiming runs for workers, and recording their outcomes.
#include "sweep/scheduler/sweep_context.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "sweep/scheduler/owner_id.hpp"
#include "sweep/store/stored_study.hpp"
#include "sweep/study/run_identity.hpp"
#include "sweep/study/study_identity.hpp"

namespace sandpile::scheduler {

namespace {

RunWeight run_weight(const SceneConfig& scene) {
  RunWeight weight;
  weight.disks_per_grain = scene.model == GrainModel::composite ? 5 : 1;
  if (scene.drops()) {
    weight.grains = scene.drop.grains;
  } else {
    double disks = 0;
    for (const auto& body : scene.bodies) disks += body.kind == BodySpec::Kind::grain ? 5 : 1;
    weight.whole = disks * scene.run_until_s.value_or(0);
  }
  return weight;
}

ExecutorOptions executor_options_for(const sweep::Study& study, const SchedulerOptions& options) {
  return {options.checkpoint_every.value_or(study.checkpoint_every), study.snapshot_drops};
}

}  // namespace

SweepContext::SweepContext(const sweep::Study& study, const SchedulerOptions& options)
    : study_(study),
      options_(options),
      executor_(executor_options_for(study, options)),
      store_(options.db),
      scope_(prepare()),
      before_(scope_.counts),
      progress_(scope_.progress, scope_.weights),
      leases_(store_, options.lease) {}

SweepContext::Scope SweepContext::prepare() {
  std::vector<store::RunSpec> specs;
  for (const sweep::RunPlan& plan : study_.runs) {
    specs.push_back(plan.spec());
    plans_.emplace(plan.id, &plan);
  }
  // One name, one content: an edited study under a stored name is refused before anything of
  // it is written (study_identity.hpp).
  if (const auto stored = store::read_stored_study(store_.db(), study_.name)) {
    if (const auto change = sweep::study_change(study_, *stored, options_.db.string())) {
      throw std::runtime_error(*change);
    }
    const auto renamed = sweep::renamed_runs(study_, *stored);
    if (!renamed.empty()) {
      std::vector<std::string> old_ids;
      for (const auto& r : renamed) old_ids.push_back(r.stored_id);
      store_.drop_members(study_.name, old_ids);
      if (!options_.quiet) {
        const auto& first = renamed.front();
        fmt::print(stderr,
                   "sandpile run: study '{}': {} run(s) have new ids, for the same parameters "
                   "under model version {} (e.g. run {}: {} was {}); they run again, and the "
                   "runs of the old ids stay in the file, listed by no study of this name\n",
                   study_.name, renamed.size(),
                   sweep::model_version_of(plans_.at(first.current_id)->scene.effects),
                   first.position, first.current_id.substr(0, 12), first.stored_id.substr(0, 12));
      }
    }
  }
  store_.register_study(study_.name, study_.text, specs);
  if (options_.retry_failed) {
    const std::int64_t reset = store_.reset_failed(study_.name);
    if (reset > 0 && !options_.quiet) {
      fmt::print(stderr, "sandpile run: {} failed run(s) of {} will run again\n", reset,
                 study_.name);
    }
  }
  // A killed `sandpile run` on this host leaves its runs leased; free them now rather than
  // after the lease expires. Their checkpoints stay.
  for (const store::RunInfo& run : store_.list_runs(study_.name)) {
    if (run.status == store::RunStatus::running && run.lease_owner &&
        is_dead_local_owner(*run.lease_owner)) {
      store_.release_run(run.id, *run.lease_owner);
    }
  }
  Scope scope{counts_in_scope(), {}, {}};
  scope.progress = {scope.counts.done, 0, scope.counts.failed,
                    scope.counts.pending + scope.counts.running, 0};
  const std::vector<store::RunInfo> runs = store_.list_runs(study_.name);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto plan = plans_.find(runs[k].id);
    const bool open =
        runs[k].status == store::RunStatus::pending || runs[k].status == store::RunStatus::running;
    if (in_scope(k) && open && plan != plans_.end()) {
      scope.progress.drops_remaining += plan->second->scene.drop.grains;
      scope.weights.emplace(runs[k].id, run_weight(plan->second->scene));
    }
  }
  return scope;
}

bool SweepContext::in_scope(std::size_t position) const {
  return static_cast<std::int64_t>(position) % options_.shard.count == options_.shard.index;
}

store::StatusCounts SweepContext::counts_in_scope() {
  // list_runs is in registration order, the order claim_next takes the shard's modulus over.
  const std::vector<store::RunInfo> runs = store_.list_runs(study_.name);
  store::StatusCounts counts;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!in_scope(k)) continue;
    switch (runs[k].status) {
      case store::RunStatus::pending:
        ++counts.pending;
        break;
      case store::RunStatus::running:
        ++counts.running;
        break;
      case store::RunStatus::done:
        ++counts.done;
        break;
      case store::RunStatus::failed:
        ++counts.failed;
        break;
    }
  }
  return counts;
}

std::optional<std::pair<store::Claim, const sweep::RunPlan*>> SweepContext::claim(
    const std::string& owner) {
  while (auto claim = store_.claim_next(study_.name, owner, options_.lease, store::Clock::now(),
                                        options_.shard)) {
    const auto plan = plans_.find(claim->run_id);
    if (plan != plans_.end()) {
      progress_.run_started();
      return std::pair{*claim, plan->second};
    }
    store_.fail_run(claim->run_id, owner,
                    fmt::format("run {} is registered in study '{}' but not in its current file "
                                "{}; run the file that registered it",
                                claim->run_id, study_.name, study_.path));
  }
  return std::nullopt;
}

void SweepContext::record(const store::Claim& claim, const std::string& owner,
                          const RunOutcome& outcome, bool lease_lost) {
  const auto& plan = *plans_.at(claim.run_id);
  {
    std::lock_guard lock(tally_mutex_);
    engine_s_ += outcome.engine_s;
  }
  if (lease_lost) {
    // Another process holds the run now; whatever we computed is not ours to write.
    fmt::print(stderr, "sandpile run: lost the lease of run {} ({}); left to its new owner\n",
               claim.run_id, plan.label);
    progress_.run_released(claim.run_id);
    return;
  }
  switch (outcome.kind) {
    case OutcomeKind::finished: {
      const store::FinishedRun run{claim.run_id,         owner,          outcome.drops,
                                   outcome.results,      outcome.wall_s, host_name(),
                                   options_.code_version};
      store_.finish_run(run);
      progress_.run_finished(claim.run_id);
      std::lock_guard lock(tally_mutex_);
      ++finished_;
      break;
    }
    case OutcomeKind::failed: {
      store_.fail_run(claim.run_id, owner, outcome.reason);
      progress_.run_failed(
          claim.run_id, plan.scene.drop.grains - static_cast<std::int64_t>(outcome.drops.size()));
      fmt::print(stderr, "sandpile run: run {} ({}) failed: {}\n", claim.run_id, plan.label,
                 outcome.reason);
      std::lock_guard lock(tally_mutex_);
      ++failed_;
      break;
    }
    case OutcomeKind::interrupted: {
      store_.release_run(claim.run_id, owner);
      progress_.run_released(claim.run_id);
      std::lock_guard lock(tally_mutex_);
      ++interrupted_;
      break;
    }
  }
}

void SweepContext::tally(SweepSummary& summary) {
  std::lock_guard lock(tally_mutex_);
  summary.before = before_;
  summary.after = counts_in_scope();
  summary.finished = finished_;
  summary.failed = failed_;
  summary.interrupted = interrupted_;
  summary.engine_s = engine_s_;
}

}  // namespace sandpile::scheduler
