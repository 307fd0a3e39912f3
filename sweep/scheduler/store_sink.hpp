// The RunSink of a run executed in this process: checkpoints and snapshots go straight to the
// store under the worker's lease, drops to the progress counters.
#pragma once

#include <string>

#include "sweep/scheduler/progress.hpp"
#include "sweep/scheduler/run_executor.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::scheduler {

class StoreSink final : public RunSink {
 public:
  StoreSink(store::ResultStore& store, std::string run_id, std::string owner, Progress& progress)
      : store_(store), run_id_(std::move(run_id)), owner_(std::move(owner)), progress_(progress) {}

  void save_checkpoint(std::int64_t drop, std::span<const std::byte> blob) override {
    store_.save_checkpoint(run_id_, owner_, drop, blob);
  }
  void save_snapshot(const PileSnapshot& snapshot) override {
    store_.save_snapshot(run_id_, snapshot);
  }
  void drops_done(std::int64_t new_drops, std::int64_t resumed) override {
    progress_.drops_done(run_id_, new_drops, resumed);
  }

 private:
  store::ResultStore& store_;
  std::string run_id_, owner_;
  Progress& progress_;
};

}  // namespace sandpile::scheduler
