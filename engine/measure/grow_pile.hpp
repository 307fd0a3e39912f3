// The one drop loop of drop-and-relax (SPEC 4). `run`, `simulate`, `bench` and `bench
// --sleeping` all grow their piles through it, so a drop is made, measured and counted the same
// way everywhere; what each does with the record (store, CSV, sums) is the caller's.
#pragma once

#include <cstdint>
#include <functional>

#include "engine/measure/drop_measurement.hpp"
#include "engine/protocol/runner.hpp"

namespace sandpile {

// What the loop hands on after each drop event.
struct GrownDrop {
  const DropEvent& event;
  const DropRecord& record;  // measured by the caller's DropMeasurement
  double engine_s = 0;       // wall time of the drop and its measurement, s
};

struct GrowLimits {
  std::int64_t drops = 0;  // drop events to make in this call, the one under way included
  // Polled before each drop, and with cut_drops inside it too. Empty: never.
  std::function<bool()> stop_requested;
  // A stop request cuts the drop under way (Runner::cut_drops_on) rather than waiting for its
  // end: the runner is then left inside the drop, and measure holds the heap before it.
  bool cut_drops = false;
};

// Makes up to limits.drops drop events: per drop Runner::drop_one, measure's record of it, and
// after_drop. A drop the runner has under way (a cut one, or one restored from a checkpoint
// inside a drop, with measure's begin_event state restored too) is finished first. Returns the
// number made, fewer than limits.drops only on a stop request. Throws InstabilityError from
// the engine, and whatever after_drop throws.
std::int64_t grow_pile(Runner& runner, DropMeasurement& measure, const GrowLimits& limits,
                       const std::function<void(const GrownDrop&)>& after_drop);

}  // namespace sandpile
