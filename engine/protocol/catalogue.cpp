// The scene catalogue: the one place that maps a scene's effect set to an instantiated
// Scene<...>. Every valid set is compiled once; an impossible one is refused with a reason.
#include "engine/protocol/catalogue_types.hpp"
#include "engine/scene/effect_rules.hpp"
#include "engine/scene/scene_error.hpp"

namespace sandpile {

std::unique_ptr<Runner> make_runner(const SceneConfig& c) {
  if (auto why = invalid_effect_reason(c.effects, c.model); !why.empty())
    throw SceneError(c.source, 0, "scene.effects", why);
  check_effect_params(c);
  using namespace catalogue_detail;
  const unsigned mask = c.effects & (2 * half_masks - 1);
  const auto f = mask < half_masks ? awake_factory(mask) : sleeping_factory(mask);
  if (!f) throw SceneError(c.source, 0, "scene.effects", "a supported combination of effects");
  return f(c);
}

}  // namespace sandpile
