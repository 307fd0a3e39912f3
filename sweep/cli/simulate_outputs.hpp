// What `sandpile simulate` writes besides its records: the options, the pictures, VTK and
// particle-dump frames at chosen drops, and the check that every output asked for is one the
// scene's protocol produces (an option that would write nothing is refused, not ignored).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "engine/measure/drop_measurement.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/render/vtk_writer.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile::cli {

struct SimulateOptions {
  std::string scene;
  std::string trajectory;
  std::int64_t every = 100;
  std::string output;
  std::optional<std::int64_t> grains;  // overrides [drop] grains
  bool quiet = false;
  std::string snapshot;             // picture of the final pile (.png or .svg)
  std::int64_t snapshot_every = 0;  // also one picture every K drops
  std::string vtk;                  // VTK series prefix: PREFIX_dK.vtp and PREFIX.pvd
  std::string dump;                 // particle dump, all frames in one file (.dump or .xyz)
  std::string colour = "grain";
  int width = 1200;
  int threads = 1;  // inside the one pile; the results are the same bits whatever the count
};

// Throws CLI::ValidationError (a usage error) for an option the scene's protocol has no use
// for: -o, --grains or --snapshot-every on explicit bodies, --trajectory on drop-and-relax.
// Makes the parent folders of every output file.
void check_simulate_outputs(const SceneConfig& scene, const SimulateOptions& options);

// Pictures, VTK and dump frames at chosen drop counts.
class SnapshotWriter {
 public:
  explicit SnapshotWriter(const SimulateOptions& o) : o_(o) {}
  void write(const Runner& runner, const DropMeasurement* measure, bool final_state);

 private:
  const SimulateOptions& o_;
  std::vector<render::VtkSeriesEntry> series_;
  std::int64_t dump_frames_ = 0;
};

// The per-drop CSV or the trajectory: a file, or stdout for "" and "-".
struct File {
  std::FILE* f = nullptr;
  bool owned = false;
  explicit File(const std::string& path);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
};

}  // namespace sandpile::cli
