// The contact loops of a contact variant (contact_variant.hpp): disk pairs of the Verlet list and
// a moving disk against a fixed body, as disk_contact.hpp and add_fixed_contact, with the pairs
// that are about to touch or have just parted (a resolved crossing acts on them for part of the
// window). Serial: a variant is a study's option, and its scenes keep the bits of any thread
// count this way.
#pragma once

#include <cmath>

#include "engine/effects/contact_variant.hpp"
#include "engine/effects/disk_contact.hpp"
#include "engine/neighbors/verlet_list.hpp"

namespace sandpile {

template <class V, class Hook>
void add_variant_disk_contacts(Disks& d, typename V::SpinState& spins, const Material& mat,
                               const PairList& pairs, OverlapGuard& guard, Hook&& hook,
                               double half_window_s) {
  const double* x = d.position.data();
  const double* v = d.velocity.data();
  double* f = d.force.data();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto i = pairs.first[p], j = pairs.second[p];
    const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
    const double reach = d.radius[i] + d.radius[j];
    const double dist2 = dx * dx + dy * dy;
    const double dvx = v[2 * i] - v[2 * j], dvy = v[2 * i + 1] - v[2 * j + 1];
    if constexpr (!V::resolved)
      if (dist2 >= reach * reach) continue;
    const double dist = std::sqrt(dist2);
    const bool apart = dist > 1e-12 * reach;
    const double nx = apart ? dx / dist : 1.0, ny = apart ? dy / dist : 0.0;
    VariantGeometry vg;
    ContactGeometry& g = vg.contact;
    g.normal.x() = nx;
    g.normal.y() = ny;
    g.overlap_m = reach - dist;
    g.normal_speed = dvx * nx + dvy * ny;
    if constexpr (V::resolved)
      if (!(g.overlap_m + V::reach_margin(g.normal_speed, half_window_s) > 0)) continue;
    g.effective_mass = pairs.effective_mass[p];
    g.tangential_speed = dvx * -ny + dvy * nx;
    if constexpr (V::needs_rotation)
      g.tangential_speed -= d.radius[i] * spins.omega[i] + d.radius[j] * spins.omega[j];
    vg.relative_speed = std::sqrt(dvx * dvx + dvy * dvy);
    vg.half_window_s = half_window_s;
    guard.check(g.overlap_m, d.radius[i], d.radius[j], i, j);
    const PairForce pf = V::evaluate(vg, mat);
    hook(i, j, g, pf);
    double fx = pf.normal * nx, fy = pf.normal * ny;
    if constexpr (V::needs_rotation) {
      fx -= pf.tangential * ny;
      fy += pf.tangential * nx;
      spins.torque[i] -= d.radius[i] * pf.tangential;
      spins.torque[j] -= d.radius[j] * pf.tangential;
    }
    f[2 * i] += fx;
    f[2 * i + 1] += fy;
    f[2 * j] -= fx;
    f[2 * j + 1] -= fy;
  }
}

// Disk i against a fixed body along the unit normal (nx, ny) into disk i, at this overlap
// (negative: a gap), as add_fixed_contact; nothing when the disk is too far to feel it.
template <class V>
void add_variant_fixed_contact(Disks& d, typename V::SpinState& spins, const Material& mat,
                               std::int32_t i, double nx, double ny, double overlap,
                               double half_window_s) {
  const double vx = d.velocity(0, i), vy = d.velocity(1, i);
  VariantGeometry vg;
  ContactGeometry& g = vg.contact;
  g.normal.x() = nx;
  g.normal.y() = ny;
  g.overlap_m = overlap;
  g.normal_speed = vx * nx + vy * ny;
  if (!(overlap + V::reach_margin(g.normal_speed, half_window_s) > 0)) return;
  g.effective_mass = d.mass[i];
  g.tangential_speed = vx * -ny + vy * nx;
  if constexpr (V::needs_rotation) g.tangential_speed -= d.radius[i] * spins.omega[i];
  vg.relative_speed = std::sqrt(vx * vx + vy * vy);
  vg.half_window_s = half_window_s;
  const PairForce f = V::evaluate(vg, mat);
  double fx = f.normal * nx, fy = f.normal * ny;
  if constexpr (V::needs_rotation) {
    fx += f.tangential * -ny;
    fy += f.tangential * nx;
    spins.torque[i] -= d.radius[i] * f.tangential;
  }
  d.force(0, i) += fx;
  d.force(1, i) += fy;
}

// How far beyond touching (m) a disk moving at (vx, vy) may be from a fixed body and still feel
// it under V: the most its gap can close in half a window.
template <class V>
double variant_margin(const Disks& d, std::int32_t i, double half_window_s) {
  return V::reach_margin(std::hypot(d.velocity(0, i), d.velocity(1, i)), half_window_s);
}

}  // namespace sandpile
