// Contacts between moving disks (Eq. 2–4, 7–10), over the Verlet list: any two disks, of
// different grains or of the same grain (at rest the spokes just touch, so they exert no
// force), as the paper says.
#pragma once

#include <cmath>
#include <type_traits>

#include "engine/effects/pair_laws.hpp"
#include "engine/neighbors/verlet_list.hpp"

namespace sandpile {

// Called for every touching pair with its geometry and force; scenes with sleeping use it to
// wake grains that are hit. The default does nothing and compiles away.
struct NoContactHook {
  void operator()(std::int32_t, std::int32_t, const ContactGeometry&, const PairForce&) const {}
};

template <class Hook>
inline constexpr bool watches_contacts = !std::is_same_v<std::remove_cvref_t<Hook>, NoContactHook>;

// One pair of the Verlet list in contact: its geometry and force, and the force on its first
// disk (the second disk gets the opposite).
struct DiskPairContact {
  ContactGeometry geometry;
  PairForce force;
  double fx, fy;  // N
};

// Pair p of the list: false when its disks do not touch. WithTangent: the tangential speed is
// wanted for a hook even where no law needs it. Reads the state only, so that pairs can be
// evaluated in any order, or side by side. Always inlined: as a call it kept its result in
// memory and cost the serial loop a third more instructions (callgrind, box bench).
template <class Laws, bool WithTangent>
[[gnu::always_inline]] inline bool disk_pair_contact(const Disks& d,
                                                     const typename Laws::SpinState& spins,
                                                     const Material& mat, const PairList& pairs,
                                                     std::size_t p, OverlapGuard& guard,
                                                     DiskPairContact& c) {
  const double* x = d.position.data();
  const double* v = d.velocity.data();
  const auto i = pairs.first[p], j = pairs.second[p];
  const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
  const double reach = d.radius[i] + d.radius[j];
  const double dist2 = dx * dx + dy * dy;
  if (dist2 >= reach * reach) return false;
  const double dist = std::sqrt(dist2);
  // Coincident centres have no normal: pick +x so the result is finite and defined.
  const bool apart = dist > 1e-12 * reach;
  // Component by component, with the operations of Eigen's dot products in their order: built
  // as a Vector2d from its two quotients, the normal went through the stack as two scalar
  // stores read back as one packed load, which the CPU cannot forward (a fifth of the loop's
  // time on the settled bed, perf annotate).
  const double nx = apart ? dx / dist : 1.0, ny = apart ? dy / dist : 0.0;
  const double dvx = v[2 * i] - v[2 * j], dvy = v[2 * i + 1] - v[2 * j + 1];
  ContactGeometry& g = c.geometry;
  g.normal.x() = nx;
  g.normal.y() = ny;
  g.overlap_m = reach - dist;
  g.normal_speed = dvx * nx + dvy * ny;
  g.effective_mass = pairs.effective_mass[p];
  g.tangential_speed = 0.0;
  guard.check(g.overlap_m, d.radius[i], d.radius[j], i, j);
  // dv·t with t = ẑ × n = (−n_y, n_x).
  if constexpr (Laws::needs_rotation)
    g.tangential_speed =
        (dvx * -ny + dvy * nx) - (d.radius[i] * spins.omega[i] + d.radius[j] * spins.omega[j]);
  else if constexpr (WithTangent)
    g.tangential_speed = dvx * -ny + dvy * nx;  // for the hook's wake test only
  const PairForce pf = Laws::evaluate(g, mat);
  c.force = pf;
  c.fx = pf.normal * nx;
  c.fy = pf.normal * ny;
  if constexpr (Laws::needs_rotation) {
    c.fx -= pf.tangential * ny;
    c.fy += pf.tangential * nx;
  }
  return true;
}

template <class Laws, class Hook = NoContactHook>
void add_disk_contacts(Disks& d, typename Laws::SpinState& spins, const Material& mat,
                       const PairList& pairs, OverlapGuard& guard, Hook&& hook = {}) {
  const auto np = pairs.size();
  double* f = d.force.data();
  DiskPairContact c;
  for (std::size_t p = 0; p < np; ++p) {
    if (!disk_pair_contact<Laws, watches_contacts<Hook>>(d, spins, mat, pairs, p, guard, c))
      continue;
    const auto i = pairs.first[p], j = pairs.second[p];
    hook(i, j, c.geometry, c.force);
    if constexpr (Laws::needs_rotation) {
      // Both torques have the same sign: the force acts at the contact point (SPEC 2.3).
      spins.torque[i] -= d.radius[i] * c.force.tangential;
      spins.torque[j] -= d.radius[j] * c.force.tangential;
    }
    f[2 * i] += c.fx;
    f[2 * i + 1] += c.fy;
    f[2 * j] -= c.fx;
    f[2 * j + 1] -= c.fy;
  }
}

}  // namespace sandpile
