// What a run's checkpoint holds beyond the engine's own bytes: the measurement's previous
// record (so d_slope etc. continue) and the drop records so far (so the finished run's rows
// equal an uninterrupted run's), the wall time already spent, and for a checkpoint taken inside
// a drop the grain centres before that drop (its avalanche is counted against them).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "engine/measure/drop_record.hpp"

namespace sandpile::scheduler {

using GrainCentres = std::unordered_map<std::int64_t, Eigen::Vector2d>;  // by grain id

struct RunCheckpoint {
  std::vector<std::byte> engine;  // Runner::checkpoint()
  DropRecord previous;            // DropMeasurement::previous()
  std::vector<DropRecord> drops;  // records of the drops completed, in order
  double wall_s = 0;              // wall-clock time spent on the run before, s
  // Inside a drop (the engine's bytes then hold it under way): DropMeasurement's
  // centres_before(). Empty between drops.
  std::optional<GrainCentres> centres_before;
};

std::vector<std::byte> encode_checkpoint(const RunCheckpoint& checkpoint);
// Throws std::runtime_error for bytes of another format or another DropRecord layout.
RunCheckpoint decode_checkpoint(std::span<const std::byte> bytes);

}  // namespace sandpile::scheduler
