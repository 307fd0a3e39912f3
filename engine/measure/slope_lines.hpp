// The measured slopes as lines over a snapshot, the same in every picture (`simulate`, the
// snapshots `run` stores): for each half-pile the ideal triangle of Eq. 11–13, apex at height H
// on the drop axis, toe where the slope angle Φ brings it down. It is the triangle whose slope is
// the stored Φ, and drawn over the pile it shows how far the heap is from the triangle that
// Eq. 13 assumes.
#pragma once

#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/heap_measures.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/state/pile_snapshot.hpp"

namespace sandpile {

void add_slope_lines(PileSnapshot& snapshot, const SurfaceProfile& profile, const PileSlope& slope);

// The runner's snapshot with the slopes of the last measured drop drawn over it.
PileSnapshot snapshot_with_slopes(const Runner& runner, const DropMeasurement& measure);

}  // namespace sandpile
