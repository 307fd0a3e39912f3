// `sandpile bench --sleeping N`: what sleeping buys on a real heap (issue 6). A composite pile
// is grown to N grains with sleeping (the wall time of that is the headline figure), then the
// same further drops are run from its state twice: with sleeping, and with every grain awake,
// and measured (Φ, line fit, N_A), so the two branches also compare in accuracy. With
// `--sleeping-from` the heap is instead a stored run's checkpoint, which skips hours of growth.
#pragma once

#include <cstdint>
#include <string>

namespace sandpile::cli {

struct SleepingBenchOptions {
  std::int64_t grains = 300;  // heap size before the compared drops
  std::int64_t compare_drops = 3;
  std::uint64_t seed = 1;
  // Instead of growing the heap, take it from the checkpoint of a stored run that has not
  // ended, with the run's scene (sweep/cli/stored_heap.hpp); grains, seed and scene_file are
  // then unused.
  std::string from_db, from_run;
  // A scene file for the heap instead of the built-in one (thresholds, L/r, integrator …); its
  // grain count and seed are replaced, and sleeping is added to its effects.
  std::string scene_file;
  // Each compared drop starts from the state of the branch with every grain awake: the awake
  // branch goes on as usual, and before each of its drops the same drop is also run with
  // sleeping from its state. Each avalanche size then has a partner from the same heap, and
  // what sleeping changes within a drop is told apart from what it changed in the heap's history.
  bool paired = false;
  // A scene file whose [sleep] thresholds the sleeping branch of the compared drops uses; the
  // heap still grows with the heap's own. Compares thresholds drop for drop on one heap.
  std::string compare_sleep_file;
  // With paired: before each compared drop, the awake branch's state is also left to itself
  // for this long (s) without a new grain, once awake and once with sleeping, and the grains
  // it displaces are counted. Tells a heap that lets go by itself from one the drop sets off.
  double hold_s = 0;
  bool json = false;
};

void run_sleeping_bench(const SleepingBenchOptions& o);

}  // namespace sandpile::cli
