// What an effect is. An effect is a type, in one file, with its name in scene files; it
// declares only the hooks it uses, and the engine calls only the declared ones (LAMMPS's fix
// masks, resolved at compile time). The list of all effects is effect_list.hpp; from it come
// the scene-file names, the validity rules, the catalogue of compiled scenes, the pair kinds
// that bound the step and the force and energy folds.
//
// Hooks (all static; any may be left out):
//   name                              scene-file name (required)
//   always_on = true                  in every scene, not named by a bit ("contact")
//   needs_rotation = true             the scene then carries spins (Spins)
//   conflict(EffectQuery, GrainModel) why the effect cannot be in this scene; "" if it can
//   missing(GrainModel)               why a scene of this model cannot do without it
//   pair_force(geometry, material, PairForce&)
//                                     a pair law, inlined into every contact (disk, platform
//                                     disk, wall) in list order
//   start_forces(ForceContext&)       sets the moving disks' forces to its own (the first term of
//                                     each sum, and the reset); at most one effect of a scene
//   add_forces(ForceContext&)         its forces and torques on the moving disks, in list order
//   add_contact_energy(ctx, double&)  elastic energy of its contacts, J (accumulated in list
//   add_bond_energy(ctx, double&)     order, contacts first, then bonds)
//   field_energy(world, material, reference_y)  potential energy in an external field, J
//   add_pair_kinds(config, SceneMasses, kinds)   the kinds of pair it adds to the step choice
#pragma once

#include <span>
#include <string_view>
#include <type_traits>

#include "engine/state/grains.hpp"

namespace sandpile {

// Which effects a scene has, asked by scene-file name: effects name each other this way, so
// that no effect's file depends on another's.
class EffectQuery {
 public:
  // names_by_bit[b] is the effect of bit 1 << b.
  constexpr EffectQuery(unsigned mask, std::span<const std::string_view> names_by_bit)
      : mask_(mask), names_(names_by_bit) {}
  constexpr bool has(std::string_view name) const {
    for (std::size_t b = 0; b < names_.size(); ++b)
      if (names_[b] == name) return (mask_ >> b) & 1u;
    return false;
  }

 private:
  unsigned mask_;
  std::span<const std::string_view> names_;
};

template <class E>
constexpr bool effect_always_on() {
  if constexpr (requires { E::always_on; })
    return E::always_on;
  else
    return false;
}

template <class E>
constexpr bool effect_needs_rotation() {
  if constexpr (requires { E::needs_rotation; })
    return E::needs_rotation;
  else
    return false;
}

template <class E>
concept PairLaw = requires {
  &E::pair_force;
};

}  // namespace sandpile
