// A parameter study: a base scene, the axes to vary and how to combine them, expanded into
// runs (one scene, one seed each) with ids that depend only on the run's own parameters.
// The study file format is documented in studies/README.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/scene_config.hpp"
#include "engine/scene/scene_error.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::sweep {

// One run of a study: its identity, its canonical parameters and the scene to run.
struct RunPlan {
  std::string id;           // hex hash of params_json and the model version
  std::string params_json;  // canonical: sorted keys, normalised numbers, seed included
  std::uint64_t seed = 0;
  SceneConfig scene;  // parsed and validated with the study's overrides and derived rules
  std::string label;  // short human description, e.g. "grain.L_over_r=4 seed=2"

  store::RunSpec spec() const;  // the store's view (common columns)
};

struct Study {
  std::string name;
  std::string path;                          // study file
  std::string text;                          // its full text, stored in the `studies` table
  std::int64_t checkpoint_every = 50;        // drops between checkpoints of a run
  std::vector<std::int64_t> snapshot_drops;  // drop counts whose full state is stored
  std::vector<RunPlan> runs;                 // in a deterministic order
};

// What a study may ask for before it is refused with a clear error, so that a typo or a
// generated file cannot exhaust the machine first: a 10^6-value axis once took 1.4 GB and over a
// minute of `check` to say nothing. Files are refused above max_file_bytes and unless they
// are regular files, always; `lifted` (--force) lifts the counts.
struct InputLimits {
  std::uintmax_t max_file_bytes = 1u << 20;  // 1 MiB, study and base scene files alike
  std::size_t max_axis_values = 1000;        // values of one [sweep] axis
  std::int64_t max_runs = 100'000;           // runs of the whole study
  bool lifted = false;
};

// Parses, validates and expands a study file. Throws SceneError naming file, line, key and
// what was expected; nothing is run or written.
Study load_study(const std::string& path, const InputLimits& limits = {});
Study load_study_text(std::string_view text, const std::string& source,
                      const InputLimits& limits = {});

// The text of a study or scene file: SceneError naming the file and the reason (the system's,
// or the limit) for a missing, unreadable, oversized or non-regular file, before reading it.
std::string read_input_file(const std::string& path, const InputLimits& limits = {});

}  // namespace sandpile::sweep
