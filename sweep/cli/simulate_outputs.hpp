// What `sandpile simulate` writes besides its records: the options, the pictures, VTK and
// particle-dump frames at chosen drops, and the check that every output asked for is one the
// scene's protocol produces (an option that would write nothing is refused, not ignored).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/measure/drop_measurement.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/render/vtk_writer.hpp"
#include "engine/scene/scene_config.hpp"
#include "sweep/cli/output_file.hpp"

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
  int threads = 1;     // inside the one pile; the results are the same bits whatever the count
  bool force = false;  // write an output even over the scene file or an SQLite file
};

// Throws CLI::ValidationError (a usage error) for an option the scene's protocol has no use
// for: -o, --grains or --snapshot-every on explicit bodies, --trajectory on drop-and-relax.
// Refuses (std::runtime_error) an output that is the scene file or an SQLite file without
// --force, and a picture that is neither .png nor .svg before anything is simulated. Makes the
// parent folders of every output file.
void check_simulate_outputs(const SceneConfig& scene, const SimulateOptions& options);

// Pictures, VTK and dump frames at chosen drop counts, each file replaced only once complete
// (output_file.hpp); the dump, all frames in one file, appears with the final state.
class SnapshotWriter {
 public:
  explicit SnapshotWriter(const SimulateOptions& o);
  ~SnapshotWriter();
  void write(const Runner& runner, const DropMeasurement* measure, bool final_state);

 private:
  const SimulateOptions& o_;
  std::vector<render::VtkSeriesEntry> series_;
  std::int64_t dump_frames_ = 0;
  std::unique_ptr<OutputFile> dump_;
};

}  // namespace sandpile::cli
