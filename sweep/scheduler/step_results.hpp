// The step a run actually used, stored with its other results: the accuracy study ranks runs
// by dt/t_c, and the automatic step can be capped below t_c/steps_per_contact by the stability
// bound, so the requested steps_per_contact alone does not say it.
#pragma once

#include <vector>

#include "engine/scene/scene_config.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::scheduler {

// dt_s, contact_time_s (the shortest t_c of the scene's pairs), contact_steps (t_c/dt) and
// dt_capped (1 when the stability bound lowered the automatic step, else 0).
std::vector<store::RunScalar> step_results(const SceneConfig& scene, double dt_s);

}  // namespace sandpile::scheduler
