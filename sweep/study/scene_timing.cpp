#include "sweep/study/scene_timing.hpp"

#include <fmt/format.h>

#include "engine/scene/scene_error.hpp"

namespace sandpile::sweep {

void check_scene_timing(const SceneConfig& scene, double dt_s, const std::string& source) {
  const auto refuse = [&](const std::string& key, const std::string& why) {
    throw SceneError(source, 0, key, why);
  };
  if (scene.drops()) {
    const auto& drop = scene.drop;
    if (drop.max_time_s < dt_s)
      refuse("drop.max_time", fmt::format("{:.6g} s is shorter than one time step ({:.3g} s): no "
                                          "drop could take a step",
                                          drop.max_time_s, dt_s));
    if (drop.max_time_s / dt_s > max_steps_per_event)
      refuse(
          "drop.max_time",
          fmt::format("{:.6g} s is {:.3g} time steps of {:.3g} s, more than the {:.0e} a drop may "
                      "take",
                      drop.max_time_s, drop.max_time_s / dt_s, dt_s, max_steps_per_event));
    if (drop.settle_window_s >= drop.max_time_s)
      refuse("drop.settle_window",
             fmt::format("{:.6g} s is not shorter than drop.max_time = {:.6g} s, the cap of every "
                         "drop: no drop could ever count as settled",
                         drop.settle_window_s, drop.max_time_s));
    if (drop.check_interval_s > drop.max_time_s)
      refuse("drop.check_interval",
             fmt::format("{:.6g} s is longer than drop.max_time = {:.6g} s: the settle test "
                         "would never run",
                         drop.check_interval_s, drop.max_time_s));
    return;
  }
  if (!scene.run_until_s) return;
  const double until = *scene.run_until_s;
  if (until < dt_s)
    refuse("run.until", fmt::format("{:.6g} s is shorter than one time step ({:.3g} s): the run "
                                    "could not take a step",
                                    until, dt_s));
  if (until / dt_s > max_steps_per_event)
    refuse("run.until",
           fmt::format("{:.6g} s is {:.3g} time steps of {:.3g} s, more than the {:.0e} "
                       "a run may take (the simulated time would stop advancing)",
                       until, until / dt_s, dt_s, max_steps_per_event));
}

}  // namespace sandpile::sweep
