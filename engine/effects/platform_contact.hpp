// Contacts of moving disks with the fixed platform disks (SPEC 2.5): the scene's pair laws,
// with infinite platform mass (m_eff = m of the moving disk) and a platform that neither
// moves nor spins.
#pragma once

#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/effects/pair_laws.hpp"
#include "engine/effects/variant_contacts.hpp"
#include "engine/integrate/pair_kind.hpp"
#include "engine/neighbors/overlapping_pairs.hpp"
#include "engine/neighbors/verlet_list.hpp"

namespace sandpile {

struct PlatformContact {
  static constexpr std::string_view name = "platform";

  using Params = PlatformParams;
  static constexpr std::string_view table = "platform";
  template <class Table>
  static void read(Table& t, Params& p) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    auto set = [](auto v, auto& out) {
      if (v) out = *v;
    };
    if (auto k = t.string("kind", {"infinite", "finite"})) p.finite = *k == "finite";
    set(t.number("length", 0, inf, true), p.length_m);
    set(t.number("radius", 0, inf, true), p.mean_radius_m);
    set(t.number("spread", 0, 1, false, true), p.relative_spread);
    set(t.number("half_width", 0, inf, true), p.initial_half_width_m);
  }

  // The platform's disks are part of the world: the neighbour search and the pictures see them.
  template <class Config>
  static void setup(World& w, const Config& c) {
    w.platform.emplace(params_of<PlatformContact>(c), 0.0, Rng(c.seed, RngStream::platform));
  }
  // An infinite platform grows under a spreading pile.
  template <class Stage>
  static bool after_rebuild(NoState&, Stage& st) {
    const auto& d = st.world().disks;
    if (d.size() == 0) return false;
    const auto& x = d.position.row(0);
    return st.world().platform->cover(x.minCoeff(), x.maxCoeff());
  }

  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    if (const ContactParams& contact = contact_params_of(ctx.config); !contact.is_default()) {
      with_contact_variant<typename Ctx::Laws>(contact, [&]<class V>() {
        add_variant<V>(ctx.world, ctx.spins, ctx.config.material, ctx.neighbors.platform_pairs(),
                       ctx.guard, 0.5 * ctx.dt_s);
      });
      return;
    }
    add<typename Ctx::Laws>(ctx.world, ctx.spins, ctx.config.material,
                            ctx.neighbors.platform_pairs(), ctx.guard);
  }

  template <class Laws>
  static void add(World& w, typename Laws::SpinState& spins, const Material& mat,
                  const PlatformPairList& pairs, OverlapGuard& guard) {
    auto& d = w.disks;
    const auto& px = w.platform->x();
    const auto& pr = w.platform->radius();
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto i = pairs.disk[p];
      const auto q = static_cast<std::size_t>(pairs.platform[p]);
      const double dx = d.position(0, i) - px[q], dy = d.position(1, i);
      const double reach = d.radius[i] + pr[q];
      const double dist2 = dx * dx + dy * dy;
      if (dist2 >= reach * reach) continue;
      const double dist = std::sqrt(dist2);
      const bool apart = dist > 1e-12 * reach;
      guard.check(reach - dist, d.radius[i], pr[q], i, -1);
      add_fixed_contact<Laws>(d, spins, mat, i, apart ? dx / dist : 0.0, apart ? dy / dist : 1.0,
                              reach - dist);
    }
  }

  // As add, under a contact variant (contact_variant.hpp).
  template <class V>
  static void add_variant(World& w, typename V::SpinState& spins, const Material& mat,
                          const PlatformPairList& pairs, OverlapGuard& guard,
                          double half_window_s) {
    auto& d = w.disks;
    const auto& px = w.platform->x();
    const auto& pr = w.platform->radius();
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto i = pairs.disk[p];
      const auto q = static_cast<std::size_t>(pairs.platform[p]);
      const double dx = d.position(0, i) - px[q], dy = d.position(1, i);
      const double reach = d.radius[i] + pr[q] + variant_margin<V>(d, i, half_window_s);
      const double dist2 = dx * dx + dy * dy;
      if (dist2 >= reach * reach) continue;
      const double dist = std::sqrt(dist2);
      const bool apart = dist > 1e-12 * reach;
      guard.check(d.radius[i] + pr[q] - dist, d.radius[i], pr[q], i, -1);
      add_variant_fixed_contact<V>(d, spins, mat, i, apart ? dx / dist : 0.0,
                                   apart ? dy / dist : 1.0, d.radius[i] + pr[q] - dist,
                                   half_window_s);
    }
  }

  // ½ Y ξ² per overlap with a platform disk.
  template <class Ctx>
  static void add_contact_energy(const Ctx& ctx, double& e) {
    const double y = ctx.config.material.normal_stiffness;
    for_each_platform_overlap(ctx.world, ctx.neighbors,
                              [&](std::int32_t, const Eigen::Vector2d&, double, double xi) {
                                e += contact_energy(y, xi);
                              });
  }

  template <class Config>
  static void add_pair_kinds(const Config& c, const SceneMasses& m, std::vector<PairKind>& kinds) {
    kinds.push_back({"disk–floor contact", c.material.normal_stiffness, c.material.normal_damping,
                     m.lightest_disk});
  }
};

}  // namespace sandpile
