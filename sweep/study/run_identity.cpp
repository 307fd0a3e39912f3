// Run ids and the store's view of a run (RunPlan::spec).
#include "sweep/study/run_identity.hpp"

#include <fmt/format.h>

#include "engine/effects/effect_list.hpp"
#include "sweep/study/sha256.hpp"
#include "sweep/study/study.hpp"

#ifndef SANDPILE_MODEL_VERSION
#error "SANDPILE_MODEL_VERSION must be defined by CMake: it enters every run id"
#endif
#define SANDPILE_STRINGIFY_INNER(x) #x
#define SANDPILE_STRINGIFY(x) SANDPILE_STRINGIFY_INNER(x)

namespace sandpile::sweep {

std::string_view model_version() {
  return SANDPILE_STRINGIFY(SANDPILE_MODEL_VERSION);
}

std::string model_version_of(unsigned effects) {
  const std::string revised = revised_effects(effects);
  std::string v(model_version());
  return revised.empty() ? v : v + ' ' + revised;
}

std::string run_id(std::string_view params_json, std::string_view version) {
  // The version goes first, on its own line, so no params_json can imitate another version.
  const auto digest = sha256_hex(fmt::format("sandpile model {}\n{}", version, params_json));
  return digest.substr(0, 32);
}

store::RunSpec RunPlan::spec() const {
  store::RunSpec s;
  s.id = id;
  s.params_json = params_json;
  s.seed = static_cast<std::int64_t>(seed);
  const bool composite = scene.model == GrainModel::composite;
  s.model = composite ? "composite" : "disk";
  // Round disks have no corner spacing; 0 marks "not a composite grain" in the NOT NULL column.
  s.l_over_r = composite ? scene.grain.l_over_r : 0.0;
  s.grains = scene.drop.grains;
  s.spread = scene.grain.relative_spread;
  const PlatformParams& platform = params_of<PlatformContact>(scene);
  if (platform.finite) s.platform_length_m = platform.length_m;
  return s;
}

}  // namespace sandpile::sweep
