// One-object JSON summaries of `run --json` and `merge --json` on stdout, for workflow engines
// (Snakemake, Nextflow, a shell with jq) that must not parse the prose on stderr.
#pragma once

#include <string>

#include "sweep/scheduler/scheduler.hpp"
#include "sweep/store/merge.hpp"

namespace sandpile::cli {

// {"study", "db", "finished", "failed", "interrupted" (by this process), "workers", "wall_s",
//  "engine_s", "stop_signal", "before": {counts}, "after": {counts}, "all_done"}, counts being
//  {"done", "failed", "pending", "running", "total"} of the runs in scope.
std::string sweep_summary_json(const scheduler::SweepSummary& summary, const std::string& study,
                               const std::string& db);

// {"output", "shards", "runs_added", "runs_finished", "runs_failed"}
std::string merge_stats_json(const store::MergeStats& stats, const std::string& output);

}  // namespace sandpile::cli
