#include "engine/scene/effect_rules.hpp"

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

}  // namespace sandpile
