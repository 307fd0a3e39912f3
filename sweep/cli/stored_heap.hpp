// A heap taken from a result store instead of grown: the engine state in the checkpoint of a
// run that has not ended, with that run's scene. A heap of 1100 grains takes hours to grow, and
// a sweep keeps the checkpoint of every run it was stopped in, so `bench --sleeping-from` can
// compare further drops from it at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/scene/scene_config.hpp"

namespace sandpile::cli {

struct StoredHeap {
  std::string run_id;
  SceneConfig scene;              // the run's, as this build expands the study stored with it
  std::vector<std::byte> engine;  // Runner::checkpoint() bytes
  std::int64_t drops = 0;         // drops in the heap
  double wall_s = 0;              // wall time the run had spent on them
  // Empty, or why the scene may not be the one the heap grew with: the run's id differs from
  // the id this build gives its parameters (another model version changed a default).
  std::string warning;
};

// Opens `db` read-only. Throws std::runtime_error naming the file and the run when there is no
// such run, it has no checkpoint (not started, or done: a finished run's checkpoint is
// deleted), its study is not stored, or its parameters are not among that study's runs.
StoredHeap load_stored_heap(const std::string& db, const std::string& run_prefix);

}  // namespace sandpile::cli
