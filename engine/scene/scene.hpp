// Scene<Effects...>: the compile-time list of effects a scene computes, a sublist of
// AllEffects in its order. The simulation folds over it (for_each), so an effect left out has
// no state and no cost; rotation state exists only if an effect in the list needs it.
#pragma once

#include <array>
#include <string_view>
#include <type_traits>

#include "engine/effects/effect_list.hpp"
#include "engine/effects/pair_laws.hpp"

namespace sandpile {

namespace scene_detail {
template <class Acc, class... Es>
struct CollectLaws {
  using type = Acc;
};
template <class... Ls, class E, class... Es>
struct CollectLaws<PairLaws<Ls...>, E, Es...> {
  using type =
      typename CollectLaws<std::conditional_t<PairLaw<E>, PairLaws<Ls..., E>, PairLaws<Ls...>>,
                           Es...>::type;
};
}  // namespace scene_detail

template <class... Effects>
struct Scene {
  template <class E>
  static constexpr bool has = (std::is_same_v<E, Effects> || ...);
  static constexpr bool needs_rotation = (effect_needs_rotation<Effects>() || ...);
  static constexpr std::array<std::string_view, sizeof...(Effects)> names{Effects::name...};
  // By scene-file name, for effects that ask about others without including them.
  static constexpr bool has_named(std::string_view name) {
    return ((Effects::name == name) || ...);
  }

  // The pair laws, in list order (friction reads the normal force, so it comes after).
  using Laws = typename scene_detail::CollectLaws<PairLaws<>, Effects...>::type;

  // f.template operator()<E>() for each effect, in list order.
  template <class F>
  static constexpr void for_each(F&& f) {
    (f.template operator()<Effects>(), ...);
  }
};

// The Scene<...> of the effects of AllEffects that are on in `mask`.
template <unsigned Mask, class Acc = Scene<>, class List = AllEffects>
struct SceneOfMask;
template <unsigned Mask, class... Ss>
struct SceneOfMask<Mask, Scene<Ss...>, EffectList<>> {
  using type = Scene<Ss...>;
};
template <unsigned Mask, class... Ss, class E, class... Es>
struct SceneOfMask<Mask, Scene<Ss...>, EffectList<E, Es...>> {
  using type =
      typename SceneOfMask<Mask,
                           std::conditional_t<effect_on<E>(Mask), Scene<Ss..., E>, Scene<Ss...>>,
                           EffectList<Es...>>::type;
};

}  // namespace sandpile
