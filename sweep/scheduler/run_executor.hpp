// One run from its plan (and its last checkpoint, if any) to its outcome: the drop loop with
// measurement, checkpoints every K drops and on a stop request (then inside the drop under
// way), and the requested snapshots.
// Where checkpoints and snapshots go is the caller's (the store, or rank 0 over MPI).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/measure/drop_record.hpp"
#include "engine/state/pile_snapshot.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::scheduler {

class RunSink {
 public:
  virtual ~RunSink() = default;
  virtual void save_checkpoint(std::int64_t drop, std::span<const std::byte> blob) = 0;
  virtual void save_snapshot(const PileSnapshot& snapshot) = 0;
  // Once per drop event, for the progress display; `resumed` drops come from a checkpoint.
  virtual void drops_done(std::int64_t new_drops, std::int64_t resumed) = 0;
};

struct ExecutorOptions {
  std::int64_t checkpoint_every = 50;        // 0: only on a stop request
  std::vector<std::int64_t> snapshot_drops;  // drop counts whose PileSnapshot is stored
};

enum class OutcomeKind {
  finished,     // all drops done: drops and results are filled
  failed,       // instability, bad scene or unusable checkpoint: reason is filled
  interrupted,  // stop requested: the state is checkpointed where it stood (if it moved)
};

struct RunOutcome {
  OutcomeKind kind = OutcomeKind::interrupted;
  std::vector<DropRecord> drops;
  std::vector<store::RunScalar> results;
  std::string reason;
  double wall_s = 0;    // the whole run, over all sessions
  double engine_s = 0;  // this session: scene set-up, restore, drops and measurements
};

// `stop_requested` is polled between drop events and inside them (about every 10 ms): a stop
// checkpoints the drop under way where it stands, and the resumed run continues it.
RunOutcome execute_run(const sweep::RunPlan& plan, const ExecutorOptions& options,
                       std::optional<std::span<const std::byte>> checkpoint, RunSink& sink,
                       const std::function<bool()>& stop_requested);

}  // namespace sandpile::scheduler
