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

template <class Laws, class Hook = NoContactHook>
void add_disk_contacts(Disks& d, typename Laws::SpinState& spins, const Material& mat,
                       const PairList& pairs, OverlapGuard& guard, Hook&& hook = {}) {
  const auto np = pairs.size();
  const double* x = d.position.data();
  const double* v = d.velocity.data();
  double* f = d.force.data();
  for (std::size_t p = 0; p < np; ++p) {
    const auto i = pairs.first[p], j = pairs.second[p];
    const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
    const double reach = d.radius[i] + d.radius[j];
    const double dist2 = dx * dx + dy * dy;
    if (dist2 >= reach * reach) continue;
    const double dist = std::sqrt(dist2);
    // Coincident centres have no normal: pick +x so the result is finite and defined.
    const Eigen::Vector2d n =
        dist > 1e-12 * reach ? Eigen::Vector2d{dx / dist, dy / dist} : Eigen::Vector2d{1, 0};
    const Eigen::Vector2d dv{v[2 * i] - v[2 * j], v[2 * i + 1] - v[2 * j + 1]};
    ContactGeometry g{n, reach - dist, dv.dot(n), pairs.effective_mass[p], 0.0};
    guard.check(g.overlap_m, d.radius[i], d.radius[j], i, j);
    if constexpr (Laws::needs_rotation)
      g.tangential_speed =
          dv.dot(tangent_of(n)) - (d.radius[i] * spins.omega[i] + d.radius[j] * spins.omega[j]);
    else if constexpr (!std::is_same_v<std::remove_cvref_t<Hook>, NoContactHook>)
      g.tangential_speed = dv.dot(tangent_of(n));  // for the hook's wake test only
    const PairForce pf = Laws::evaluate(g, mat);
    hook(i, j, g, pf);
    double fx = pf.normal * n.x(), fy = pf.normal * n.y();
    if constexpr (Laws::needs_rotation) {
      fx -= pf.tangential * n.y();
      fy += pf.tangential * n.x();
      // Both torques have the same sign: the force acts at the contact point (SPEC 2.3).
      spins.torque[i] -= d.radius[i] * pf.tangential;
      spins.torque[j] -= d.radius[j] * pf.tangential;
    }
    f[2 * i] += fx;
    f[2 * i + 1] += fy;
    f[2 * j] -= fx;
    f[2 * j + 1] -= fy;
  }
}

}  // namespace sandpile
