// The times of a scene checked against each other and against its time step, before anything
// runs: `settle_window = 5` with `max_time = 1` once passed `check` and every drop then ended
// unsettled; `[run] until = 1e14` simulated 0 s in 0 steps and was stored as done.
#pragma once

#include <string>

#include "engine/scene/scene_config.hpp"

namespace sandpile::sweep {

// More steps than this and the simulated time, a double, stops advancing by dt in any useful
// way (2^53 is about 9e15); it is also years of one core.
inline constexpr double max_steps_per_event = 1e15;

// Throws SceneError naming `source` and the key: a drop whose cap (max_time) is not longer than
// its settle window or than one step, a settle test less often than once per cap, an explicit
// run (until) shorter than one step or longer than max_steps_per_event steps.
void check_scene_timing(const SceneConfig& scene, double dt_s, const std::string& source);

}  // namespace sandpile::sweep
