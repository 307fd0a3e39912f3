#include "sweep/scheduler/step_results.hpp"

#include "engine/integrate/time_step.hpp"
#include "engine/scene/pair_kinds.hpp"

namespace sandpile::scheduler {

std::vector<store::RunScalar> step_results(const SceneConfig& scene, double dt_s) {
  const double contact_time = time_step_from_pairs(pair_kinds(scene), 1).contact_time_s;
  const bool capped = scene_step(scene).capped;
  return {
      {"dt_s", dt_s, "s"},
      {"contact_time_s", contact_time, "s"},
      {"contact_steps", contact_time / dt_s, "1"},
      {"dt_capped", capped ? 1.0 : 0.0, "1"},
  };
}

}  // namespace sandpile::scheduler
