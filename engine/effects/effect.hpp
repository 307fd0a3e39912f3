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
//
// Parameters (the effect reads and checks its own scene-file table; the scene holds them under
// the effect's name, engine/scene/effect_params.hpp, and params_of<E>(config) reads them):
//   Params, table                     its parameters and the name of their table
//   read(TableReader&, Params&)       reads and checks the table's keys
//   check(config) -> ParamError       a rule between its parameters and the rest of the scene
//
// State and the hooks of a stateful effect (State is kept by the simulation, one per effect of
// the scene, in list order: engine/protocol/effect_states.hpp; a hook without State gets NoState):
//   State, make_state(config, dt)     what it keeps between steps (default-made without
//                                     make_state)
//   setup(world, config)              once, before the scene's bodies are placed
//   moving_disks(state), moving_grains(state)    the set the stages visit instead of all
//                                     (at most one effect); contact_hook(state, world) then
//                                     watches every contact of the force loops
//   disks_added(state, stage)         grains were appended (a drop, the initial bodies)
//   after_rebuild(state, stage) -> bool   after a neighbour rebuild; true if it changed the
//                                     disks or bodies (the lists are then built again)
//   grains_removed(state, stage, flags)   after stage.remove_grains(flags)
//   after_step(state, stage)          at the end of every step
//   begin_drop(state, stage, drop, grain), end_drop(state, stage, GrainLoss&)
//   settle_refused(state, stage) -> bool  the drop may not end yet although all is at rest
//   describe(state, archive)          its part of a checkpoint; restored(state, stage) after
//   describe_drop(state, archive)     what a checkpoint inside a drop adds (read after
//                                     restored): what lasts only while a drop runs
//   revision                          static constexpr int (1 if absent): raised when its law
//                                     changes results; it enters the ids of runs that use it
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

// The state of an effect that keeps none.
struct NoState {};

// A broken rule between an effect's parameters and the rest of the scene: the key to fix and
// what it must be; no error when key is empty.
struct ParamError {
  std::string_view key, expected;
  explicit operator bool() const { return !key.empty(); }
};

// Effect E's parameters in a scene (Config is SceneConfig, which effects do not include).
template <class E, class Config>
decltype(auto) params_of(Config& c) {
  return c.effect_params.template of<E>();
}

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
