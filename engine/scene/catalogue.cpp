// The scene catalogue: the one place that maps a scene's effect set to an instantiated
// Scene<...>. Every valid set is compiled once; an impossible one is refused with a reason.
#include "engine/scene/catalogue.hpp"

#include "engine/scene/catalogue_types.hpp"
#include "engine/scene/scene_error.hpp"

namespace sandpile {

std::string invalid_effect_reason(unsigned mask, GrainModel model) {
  return std::string(effect_conflict(mask, model));
}

void check_effect_params(const SceneConfig& c) {
  ParamError err;
  AllEffects::for_each([&]<class E>() {
    if constexpr (requires { E::check(c); })
      if (!err && effect_on<E>(c.effects)) err = E::check(c);
  });
  if (err) throw SceneError(c.source, 0, std::string(err.key), std::string(err.expected));
}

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
