// The type-level half of the scene catalogue: the Scene<...> of each effect mask, and the
// factory tables. The tables are compiled in two translation units (without and with sleeping)
// so that a build can instantiate them on two cores.
#pragma once

#include <array>
#include <memory>
#include <utility>

#include "engine/protocol/simulation.hpp"
#include "engine/scene/effect_rules.hpp"

namespace sandpile::catalogue_detail {

// Masks below half_masks have no sleeping; half_masks + m is m with sleeping.
inline constexpr unsigned half_masks = effect_mask_count / 2;
static_assert(effect_sleeping == half_masks, "sleeping is the last effect with a bit");

using Factory = std::unique_ptr<Runner> (*)(const SceneConfig&);

template <unsigned M>
std::unique_ptr<Runner> build(const SceneConfig& c) {
  return std::make_unique<Simulation<typename SceneOfMask<M>::type>>(c);
}

template <unsigned Offset, unsigned... Ms>
constexpr std::array<Factory, half_masks> table(std::integer_sequence<unsigned, Ms...>) {
  return {(valid_effect_set(Offset + Ms) ? &build<Offset + Ms> : nullptr)...};
}

// Defined in catalogue_awake.cpp and catalogue_sleeping.cpp.
Factory awake_factory(unsigned mask);
Factory sleeping_factory(unsigned mask);

}  // namespace sandpile::catalogue_detail
