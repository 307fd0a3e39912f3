// The kinds of pair a scene can produce, with the lightest disks its size law allows: the
// input of the automatic time step and of the stability check (SPEC 3). Each effect states its
// own kinds (add_pair_kinds); this file finds the masses they are made of.
#pragma once

#include <vector>

#include "engine/integrate/step_choice.hpp"
#include "engine/integrate/time_step.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile {

std::vector<PairKind> pair_kinds(const SceneConfig& config);

// The step of the scene (engine/integrate/step_choice.hpp); throws SceneError for a scene with
// nothing in it or a user step above the stability bound.
StepChoice scene_step(const SceneConfig& config);
double scene_dt(const SceneConfig& config);  // scene_step(config).dt_s

// Smallest and largest size the clipped Gaussian can draw (L or r, m).
double min_size(const GrainParams& g);
double max_size(const GrainParams& g);

}  // namespace sandpile
