// The parameters of a scene's effects, each under its effect's scene-file name. An effect's
// Params type lives in the effect's own file and is read from its own table
// (effect_tables.hpp), so a new effect with parameters needs no member of SceneConfig; the
// scene holds whatever effects it is given, listed or not (a test's own effect too).
#pragma once

#include <any>
#include <map>
#include <string>
#include <string_view>

namespace sandpile {

class EffectParams {
 public:
  // Effect E's parameters, made with their defaults on first use.
  template <class E>
  typename E::Params& of() {
    return get<typename E::Params>(E::name);
  }
  // Effect E's parameters; the defaults where nothing was set.
  template <class E>
  const typename E::Params& of() const {
    return get<typename E::Params>(E::name);
  }

  // The parameters of the effect named `effect`, of type P, for an effect that reads another's
  // by name (effects do not include each other's files). Throws std::bad_any_cast for a P that
  // is not that effect's.
  template <class P>
  P& get(std::string_view effect) {
    auto it = params_.find(effect);
    if (it == params_.end()) it = params_.emplace(std::string(effect), P{}).first;
    return std::any_cast<P&>(it->second);
  }
  template <class P>
  const P& get(std::string_view effect) const {
    static const P defaults{};
    const auto it = params_.find(effect);
    return it == params_.end() ? defaults : std::any_cast<const P&>(it->second);
  }

 private:
  std::map<std::string, std::any, std::less<>> params_;
};

}  // namespace sandpile
