// An explicit-body scene as a run of the sweep: the bodies are integrated to `run.until`, and
// what the accuracy study measures on them goes to the run's results (energy drift, the
// restitution of disk pairs colliding, the step and the steps taken), with the disks' state
// at a few common instants stored as snapshots, so `analyze accuracy` can compare the
// trajectories of runs that differ only in integrator and step.
#pragma once

#include <functional>

#include "sweep/scheduler/run_executor.hpp"

namespace sandpile::scheduler {

// Sample instants of a probe: run.until · k / probe_samples, k = 1 … probe_samples; the state
// at instant k is the snapshot with `drop` = k.
inline constexpr int probe_samples = 4;
// Energy is evaluated this many times over the run (and at every sample instant).
inline constexpr int probe_energy_checks = 256;

// No checkpoints: a probe is short, and a stopped one starts afresh on the next claim.
RunOutcome execute_probe(const sweep::RunPlan& plan, RunSink& sink,
                         const std::function<bool()>& stop_requested);

}  // namespace sandpile::scheduler
