// The drop loop of a stored run. Failures of the physics (InstabilityError) or of the scene
// (SceneError) become a failed outcome with the reason; store errors from the sink propagate,
// since they mean the run is no longer ours to write.
#include "sweep/scheduler/run_executor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/grow_pile.hpp"
#include "engine/measure/slope_lines.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_error.hpp"
#include "sweep/scheduler/probe_executor.hpp"
#include "sweep/scheduler/run_checkpoint.hpp"
#include "sweep/scheduler/run_results.hpp"
#include "sweep/scheduler/step_results.hpp"

namespace sandpile::scheduler {

namespace {

using SteadyClock = std::chrono::steady_clock;

double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

class DropLoop {
 public:
  DropLoop(const sweep::RunPlan& plan, const ExecutorOptions& options, RunSink& sink)
      : plan_(plan), options_(options), sink_(sink) {}

  RunOutcome run(std::optional<std::span<const std::byte>> checkpoint,
                 const std::function<bool()>& stop_requested) {
    const auto started = SteadyClock::now();
    RunOutcome outcome;
    double wall_before = 0;
    try {
      runner_ = make_runner(plan_.scene);
      measure_.emplace(plan_.scene);
      engine_s_ += seconds_since(started);
      if (checkpoint) {
        wall_before = resume(*checkpoint);
      } else if (wants_snapshot(0)) {
        sink_.save_snapshot(runner_->snapshot());
      }
      const std::int64_t total = plan_.scene.drop.grains;
      std::int64_t saved = static_cast<std::int64_t>(drops_.size());
      const GrowLimits limits{std::max<std::int64_t>(0, total - saved), stop_requested, true};
      grow_pile(*runner_, *measure_, limits, [&](const GrownDrop& grown) {
        drops_.push_back(grown.record);
        engine_s_ += grown.engine_s;
        sink_.drops_done(1, 0);
        const auto k = static_cast<std::int64_t>(drops_.size());
        if (wants_snapshot(k)) sink_.save_snapshot(snapshot_with_slopes(*runner_, *measure_));
        if (options_.checkpoint_every > 0 && k % options_.checkpoint_every == 0 && k < total) {
          save(wall_before + seconds_since(started));
          saved = k;
        }
      });
      if (static_cast<std::int64_t>(drops_.size()) < total) {
        // A stop: the drop under way is checkpointed where it stands.
        if (runner_->drop_under_way() || static_cast<std::int64_t>(drops_.size()) > saved) {
          save(wall_before + seconds_since(started));
        }
        outcome.kind = OutcomeKind::interrupted;
      } else {
        outcome.kind = OutcomeKind::finished;
        outcome.results = summarise_run(drops_);
        const auto step = step_results(plan_.scene, runner_->dt());
        outcome.results.insert(outcome.results.end(), step.begin(), step.end());
      }
    } catch (const InstabilityError& e) {
      outcome.kind = OutcomeKind::failed;
      outcome.reason = fmt::format("instability after {} drops: {}", drops_.size(), e.what());
    } catch (const SceneError& e) {
      outcome.kind = OutcomeKind::failed;
      outcome.reason = fmt::format("scene: {}", e.what());
    }
    outcome.drops = std::move(drops_);
    outcome.wall_s = wall_before + seconds_since(started);
    outcome.engine_s = engine_s_;
    return outcome;
  }

 private:
  bool wants_snapshot(std::int64_t drop) const {
    return std::find(options_.snapshot_drops.begin(), options_.snapshot_drops.end(), drop) !=
           options_.snapshot_drops.end();
  }

  // Returns the wall time already spent. An unusable checkpoint (another build, a damaged
  // blob) is a failure of this run, and --retry-failed starts it afresh without it.
  double resume(std::span<const std::byte> bytes) {
    const auto t0 = SteadyClock::now();
    RunCheckpoint checkpoint;
    try {
      checkpoint = decode_checkpoint(bytes);
      runner_->restore(checkpoint.engine);
    } catch (const std::runtime_error& e) {
      throw SceneError(plan_.scene.source, 0, "",
                       fmt::format("cannot resume run {} from its "
                                   "checkpoint: {}",
                                   plan_.id, e.what()));
    }
    // Inside a drop the engine counts the drop under way; the records do not yet.
    const bool in_drop = runner_->drop_under_way();
    if (runner_->drops_done() - (in_drop ? 1 : 0) !=
            static_cast<std::int64_t>(checkpoint.drops.size()) ||
        in_drop != checkpoint.centres_before.has_value()) {
      throw SceneError(plan_.scene.source, 0, "",
                       fmt::format("checkpoint of run {} has {} drop records for {} drops{}",
                                   plan_.id, checkpoint.drops.size(), runner_->drops_done(),
                                   in_drop ? ", the last under way" : ""));
    }
    measure_->set_previous(checkpoint.previous);
    if (checkpoint.centres_before) measure_->set_centres_before(*checkpoint.centres_before);
    drops_ = std::move(checkpoint.drops);
    engine_s_ += seconds_since(t0);
    sink_.drops_done(0, static_cast<std::int64_t>(drops_.size()));
    return checkpoint.wall_s;
  }

  void save(double wall_s) {
    RunCheckpoint checkpoint{runner_->checkpoint(), measure_->previous(), drops_, wall_s, {}};
    if (runner_->drop_under_way()) checkpoint.centres_before = measure_->centres_before();
    sink_.save_checkpoint(static_cast<std::int64_t>(drops_.size()), encode_checkpoint(checkpoint));
  }

  const sweep::RunPlan& plan_;
  const ExecutorOptions& options_;
  RunSink& sink_;
  std::unique_ptr<Runner> runner_;
  std::optional<DropMeasurement> measure_;
  std::vector<DropRecord> drops_;
  double engine_s_ = 0;
};

}  // namespace

RunOutcome execute_run(const sweep::RunPlan& plan, const ExecutorOptions& options,
                       std::optional<std::span<const std::byte>> checkpoint, RunSink& sink,
                       const std::function<bool()>& stop_requested) {
  // Explicit bodies (no drops) are an accuracy probe: probe_executor.cpp.
  if (!plan.scene.drops()) return execute_probe(plan, sink, stop_requested);
  return DropLoop(plan, options, sink).run(checkpoint, stop_requested);
}

}  // namespace sandpile::scheduler
