// Which effect sets a scene may have: the rules each effect states (effect_list.hpp), with
// the reason for a refusal in the words of scene files.
#pragma once

#include <string>

#include "engine/scene/scene_config.hpp"

namespace sandpile {

// Empty when the set is possible for this model; otherwise why not.
std::string invalid_effect_reason(unsigned mask, GrainModel model);
// Throws SceneError for the first rule between an effect's parameters and the scene that the
// scene breaks (the effects' check hooks, in list order).
void check_effect_params(const SceneConfig& c);

}  // namespace sandpile
