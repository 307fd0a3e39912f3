// The one list of effects. Everything else about the set of effects is generated from it: the
// names scene files may use, the bit of each effect in a scene's mask, the validity rules, the
// catalogue of compiled scenes (engine/protocol/catalogue_types.hpp), the pair kinds of the step
// choice and the order of the force and energy folds. Adding an effect is its file plus one
// line here (effect.hpp lists the hooks it may declare).
//
// The order is the order of the folds. The forces of one disk are summed in this order, so
// changing it changes results in the last bits: contacts, then springs, then fixed bodies.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "engine/effects/coulomb_friction.hpp"
#include "engine/effects/edge_removal.hpp"
#include "engine/effects/effect.hpp"
#include "engine/effects/grain_springs.hpp"
#include "engine/effects/gravity.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/effects/platform_contact.hpp"
#include "engine/effects/sleeping.hpp"
#include "engine/effects/walls.hpp"

namespace sandpile {

template <class... Es>
struct EffectList {
  static constexpr std::size_t size = sizeof...(Es);
  // f.template operator()<E>() for each effect, in order.
  template <class F>
  static constexpr void for_each(F&& f) {
    (f.template operator()<Es>(), ...);
  }
};

using AllEffects = EffectList<Gravity, NormalContact, CoulombFriction, GrainSprings,
                              PlatformContact, EdgeRemoval, Walls, Sleeping>;

namespace effect_detail {
// The names of the effects that have a bit, by bit.
constexpr auto names_by_bit() {
  constexpr std::size_t optional = [] {
    std::size_t n = 0;
    AllEffects::for_each([&]<class E>() { n += effect_always_on<E>() ? 0 : 1; });
    return n;
  }();
  std::array<std::string_view, optional> out{};
  std::size_t b = 0;
  AllEffects::for_each([&]<class E>() {
    if (!effect_always_on<E>()) out[b++] = E::name;
  });
  return out;
}
inline constexpr auto bit_names = names_by_bit();
}  // namespace effect_detail

// The bit of an effect in a scene's mask; 0 for an effect every scene has.
template <class E>
constexpr unsigned effect_bit() {
  if constexpr (effect_always_on<E>()) {
    return 0;
  } else {
    unsigned bit = 0, b = 0;
    AllEffects::for_each([&]<class F>() {
      if (effect_always_on<F>()) return;
      if (std::is_same_v<E, F>) bit = 1u << b;
      ++b;
    });
    return bit;
  }
}

template <class E>
constexpr bool effect_on(unsigned mask) {
  return effect_always_on<E>() || (mask & effect_bit<E>()) != 0;
}

// The bits by name, for code that builds scenes in C++ (tests, the benchmark scenes).
inline constexpr unsigned effect_gravity = effect_bit<Gravity>();
inline constexpr unsigned effect_friction = effect_bit<CoulombFriction>();
inline constexpr unsigned effect_springs = effect_bit<GrainSprings>();
inline constexpr unsigned effect_platform = effect_bit<PlatformContact>();
inline constexpr unsigned effect_removal = effect_bit<EdgeRemoval>();
inline constexpr unsigned effect_walls = effect_bit<Walls>();
inline constexpr unsigned effect_sleeping = effect_bit<Sleeping>();
inline constexpr unsigned effect_mask_count = 1u << effect_detail::bit_names.size();

struct EffectName {
  std::string_view name;
  unsigned bit;  // 0 for an effect every scene has ("contact")
};

inline constexpr auto effect_names = [] {
  std::array<EffectName, AllEffects::size> out{};
  std::size_t k = 0;
  AllEffects::for_each([&]<class E>() { out[k++] = {E::name, effect_bit<E>()}; });
  return out;
}();

// An effect's revision: 1 unless it declares `static constexpr int revision`. A change of one
// effect's results bumps its revision instead of the model version, so that only the runs of
// scenes with that effect are renamed (sweep/study/run_identity.hpp).
template <class E>
constexpr int effect_revision() {
  if constexpr (requires { E::revision; })
    return E::revision;
  else
    return 1;
}

// The effects of the set whose revision is above 1, as "name.revision" joined by spaces, in
// list order; empty when every effect of the set is at its first revision.
inline std::string revised_effects(unsigned mask) {
  std::string out;
  AllEffects::for_each([&]<class E>() {
    if (!effect_on<E>(mask) || effect_revision<E>() == 1) return;
    if (!out.empty()) out += ' ';
    out += std::string(E::name) + '.' + std::to_string(effect_revision<E>());
  });
  return out;
}

// Why the effect set cannot be a scene of this grain model: the first rule broken, in list
// order; empty when it can.
constexpr std::string_view effect_conflict(unsigned mask, GrainModel model) {
  const EffectQuery on(mask, effect_detail::bit_names);
  std::string_view why;
  AllEffects::for_each([&]<class E>() {
    if (!why.empty()) return;
    if (effect_on<E>(mask)) {
      if constexpr (requires { E::conflict(on, model); }) why = E::conflict(on, model);
    } else {
      if constexpr (requires { E::missing(model); }) why = E::missing(model);
    }
  });
  return why;
}

// A set that some grain model can have: the catalogue compiles exactly these.
constexpr bool valid_effect_set(unsigned mask) {
  return effect_conflict(mask, GrainModel::disk).empty() ||
         effect_conflict(mask, GrainModel::composite).empty();
}

}  // namespace sandpile
