// What `analyze accuracy` reads of each run: its parameters flattened to "section.key" leaves
// (so runs can be grouped by everything except the accuracy knobs), its per-run results, its
// wall time, and for explicit-body runs the disk positions at the sample instants.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "analysis/db/results_reader.hpp"
#include "analysis/result.hpp"
#include "analysis/trajectory_error.hpp"

namespace sandpile::analysis::db {

struct AccuracyRun {
  std::string id;
  std::int64_t seed = 0;
  std::int64_t grains = 0;  // drop-and-relax N; 0 for an explicit-body run (a probe)
  // Leaves of params_json without the seed: "scene.integrator" → "gear6"; array elements as
  // "scene.effects[]", one entry per element, sorted.
  std::multimap<std::string, std::string> params;
  std::map<std::string, double> results;  // name → value; NULL reads as NaN
  double wall_s = 0;
  std::vector<PositionSample> samples;  // probes: the snapshots in instant order
};

// Names of the studies that have done runs, sorted: `analyze accuracy` forms families within
// each study, so a step sweep and a threshold study in one file keep their own references.
Result<std::vector<std::string>> studies_with_done_runs(const std::filesystem::path& database);

Result<std::vector<AccuracyRun>> load_accuracy_runs(const std::filesystem::path& database,
                                                    const std::vector<RunRow>& runs);

}  // namespace sandpile::analysis::db
