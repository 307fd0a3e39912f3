// The folds over a scene's effects (Scene<...>, in list order): the forces and torques on the
// moving disks, the elastic energy (every contact, then every bond) and the potential energy in
// external fields. An effect takes part in a fold only through the hook it declares
// (engine/effects/effect.hpp).
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <utility>

#include "engine/effects/effect_context.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/state/disk_range.hpp"

namespace sandpile {

// How many effects of S start the force sum (start_forces) instead of adding to zeroed
// forces; at most one may.
template <class S, class Ctx>
constexpr int force_starters() {
  int n = 0;
  S::for_each([&]<class E>() {
    if constexpr (requires { E::start_forces(std::declval<Ctx&>()); }) ++n;
  });
  return n;
}

// Resets the moving disks' forces (and torques) and adds every effect's forces.
template <class S, class Ctx>
void fold_forces(Ctx& ctx) {
  constexpr int starters = force_starters<S, Ctx>();
  static_assert(starters <= 1, "two effects start the force sum");
  auto& d = ctx.world.disks;
  if constexpr (starters == 0)
    for_each_disk(ctx.disks, [&](std::int32_t k) { d.force.col(k).setZero(); });
  if constexpr (Ctx::Laws::needs_rotation) {
    if constexpr (covers_all_disks<decltype(ctx.disks)>)
      ctx.spins.torque.setZero();
    else
      for_each_disk(ctx.disks, [&](std::int32_t k) { ctx.spins.torque[k] = 0; });
  }
  S::for_each([&]<class E>() {
    if constexpr (requires { E::start_forces(ctx); }) E::start_forces(ctx);
  });
  S::for_each([&]<class E>() {
    if constexpr (requires { E::add_forces(ctx); }) E::add_forces(ctx);
  });
}

template <class S, class Ctx>
double fold_elastic_energy(const Ctx& ctx) {
  double e = 0;
  S::for_each([&]<class E>() {
    if constexpr (requires { E::add_contact_energy(ctx, e); }) E::add_contact_energy(ctx, e);
  });
  S::for_each([&]<class E>() {
    if constexpr (requires { E::add_bond_energy(ctx, e); }) E::add_bond_energy(ctx, e);
  });
  return e;
}

template <class S>
double fold_field_energy(const World& w, const Material& m, double reference_y) {
  double e = 0;
  S::for_each([&]<class E>() {
    if constexpr (requires { E::field_energy(w, m, reference_y); })
      e += E::field_energy(w, m, reference_y);
  });
  return e;
}

// An overlap beyond the guard is an instability, with the pair it happened in.
inline void throw_if_tripped(const OverlapGuard& g, std::int64_t step, double time_s) {
  if (!g.tripped) return;
  throw InstabilityError(
      InstabilityKind::overlap, step, time_s,
      fmt::format("overlap of {:.3g} of the smaller radius between disk {} and {} (guard {:.3g})",
                  g.fraction, g.first,
                  g.second < 0 ? std::string("a fixed body") : std::to_string(g.second),
                  g.max_fraction));
}

}  // namespace sandpile
