// A RunSink that keeps what a run hands it in memory, for tests that run one run in-process.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "engine/state/pile_snapshot.hpp"
#include "sweep/scheduler/run_executor.hpp"

namespace sandpile::scheduler::test {

class MemorySink final : public RunSink {
 public:
  void save_checkpoint(std::int64_t drop, std::span<const std::byte> blob) override {
    checkpoint_drop = drop;
    checkpoint.assign(blob.begin(), blob.end());
    ++checkpoints;
  }
  void save_snapshot(const PileSnapshot& snapshot) override { snapshots[snapshot.drop] = snapshot; }
  void drops_done(std::int64_t new_drops, std::int64_t resumed) override {
    this->new_drops += new_drops;
    this->resumed += resumed;
  }
  std::int64_t checkpoint_drop = 0, checkpoints = 0, new_drops = 0, resumed = 0;
  std::vector<std::byte> checkpoint;
  std::map<std::int64_t, PileSnapshot> snapshots;
};

}  // namespace sandpile::scheduler::test
