// What `sandpile check` reports besides the runs themselves: which of them an existing result
// store already holds, and a rough cost from each scene's time step. Reads only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/scene_config.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::sweep {

struct StoredStatus {
  bool database_exists = false;
  std::map<std::string, std::string> status_by_id;  // the study's runs found in the file
  std::optional<std::string> change;  // the store holds other content under the name (run refuses)
  std::int64_t count(const std::string& status) const;
};

// Opens the file read-only (store::open_store_read_only) and never creates or changes it; a
// missing file gives database_exists = false. Throws StoreError for a foreign or corrupt file.
StoredStatus read_stored_status(const std::filesystem::path& database, const Study& study);

// Rough cost of one run, in steps and in disk-steps (one disk moved through one step), from the
// time step the engine would choose (make_runner). Drop-and-relax: drop k integrates about k
// grains of d disks (d = 5 composite, 1 round; platform disks are fixed and cost nothing), for
//   between  (√(2h/g) + settle_window) / dt   (free fall from the release height, then the
//                                               settle window: no event is shorter)
//   and      max_time / dt                     (the cap per event),
// so disk-steps = steps per event · d · N(N+1)/2. Explicit bodies: until/dt steps of all disks.
// With the sleeping effect, sleeping grains are skipped, so disk-steps overestimate.
struct RunCost {
  double dt_s = 0;
  double steps_min = 0, steps_max = 0;
  double disk_steps_min = 0, disk_steps_max = 0;
};
RunCost estimate_cost(const SceneConfig& scene);

// Everything `check` validates beyond parsing, and what `run` requires before it opens the
// store: every run's scene is built (make_runner: effect combinations, the time step against
// the stability bound) and costed. Throws SceneError naming the file and the key.
struct StudyEstimate {
  std::vector<RunCost> costs;         // per run, in study order
  std::vector<std::string> warnings;  // each names the file, the run and the keys to look at
};
StudyEstimate validate_study(const Study& study);

// A step this small is no sandpile of this model (the paper's scenes step about 1e-6 s); it
// comes from a typo or an absurd material constant and costs days per drop.
inline constexpr double smallest_sensible_dt_s = 1e-8;

}  // namespace sandpile::sweep
