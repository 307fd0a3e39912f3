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
  const Eigen::Vector2d n =
      dist > 1e-12 * reach ? Eigen::Vector2d{dx / dist, dy / dist} : Eigen::Vector2d{1, 0};
  const Eigen::Vector2d dv{v[2 * i] - v[2 * j], v[2 * i + 1] - v[2 * j + 1]};
  ContactGeometry& g = c.geometry;
  g = ContactGeometry{n, reach - dist, dv.dot(n), pairs.effective_mass[p], 0.0};
  guard.check(g.overlap_m, d.radius[i], d.radius[j], i, j);
  if constexpr (Laws::needs_rotation)
    g.tangential_speed =
        dv.dot(tangent_of(n)) - (d.radius[i] * spins.omega[i] + d.radius[j] * spins.omega[j]);
  else if constexpr (WithTangent)
    g.tangential_speed = dv.dot(tangent_of(n));  // for the hook's wake test only
  const PairForce pf = Laws::evaluate(g, mat);
  c.force = pf;
  c.fx = pf.normal * n.x();
  c.fy = pf.normal * n.y();
  if constexpr (Laws::needs_rotation) {
    c.fx -= pf.tangential * n.y();
    c.fy += pf.tangential * n.x();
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
