// Flat frictional walls of a box: a floor at y = 0 and side walls at x = 0 and x = width, with
// the scene's pair laws (as LAMMPS fix wall/gran). Used by the benchmark box scene.
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/effects/guarded_slices.hpp"
#include "engine/effects/pair_laws.hpp"
#include "engine/effects/variant_contacts.hpp"
#include "engine/integrate/pair_kind.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct WallParams {
  double width_m = 0.1;  // side walls at x = 0 and x = width
};

struct Walls {
  static constexpr std::string_view name = "walls";

  static constexpr std::string_view conflict(const EffectQuery& on, GrainModel) {
    return on.has("platform") ? "walls and platform cannot be combined" : "";
  }

  using Params = WallParams;
  static constexpr std::string_view table = "walls";
  template <class Table>
  static void read(Table& t, Params& p) {
    if (auto w = t.number("width", 0, std::numeric_limits<double>::infinity(), true))
      p.width_m = *w;
  }

  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    const WallParams& walls = params_of<Walls>(ctx.config);
    if (const ContactParams& contact = contact_params_of(ctx.config); !contact.is_default()) {
      with_contact_variant<typename Ctx::Laws>(contact, [&]<class V>() {
        add_variant<V>(ctx.world, ctx.spins, ctx.config.material, walls, ctx.guard, ctx.disks,
                       0.5 * ctx.dt_s);
      });
      return;
    }
    for_guarded_slices(ctx.team, ctx.disks, ctx.guard, [&](const auto& disks, OverlapGuard& g) {
      add<typename Ctx::Laws>(ctx.world, ctx.spins, ctx.config.material, walls, g, disks);
    });
  }

  template <class Laws, class Range>
  static void add(World& w, typename Laws::SpinState& spins, const Material& mat,
                  const WallParams& walls, OverlapGuard& guard, const Range& range) {
    auto& d = w.disks;
    for_each_disk(range, [&](std::int32_t i) {
      const double r = d.radius[i], x = d.position(0, i), y = d.position(1, i);
      if (y < r) {
        guard.check(r - y, r, r, i, -1);
        add_fixed_contact<Laws>(d, spins, mat, i, 0.0, 1.0, r - y);
      }
      if (x < r) {
        guard.check(r - x, r, r, i, -1);
        add_fixed_contact<Laws>(d, spins, mat, i, 1.0, 0.0, r - x);
      }
      if (x > walls.width_m - r) {
        guard.check(x - (walls.width_m - r), r, r, i, -1);
        add_fixed_contact<Laws>(d, spins, mat, i, -1.0, 0.0, x - (walls.width_m - r));
      }
    });
  }

  // As add, under a contact variant (contact_variant.hpp), on one thread.
  template <class V, class Range>
  static void add_variant(World& w, typename V::SpinState& spins, const Material& mat,
                          const WallParams& walls, OverlapGuard& guard, const Range& range,
                          double half_window_s) {
    auto& d = w.disks;
    for_each_disk(range, [&](std::int32_t i) {
      const double r = d.radius[i], x = d.position(0, i), y = d.position(1, i);
      const double margin = variant_margin<V>(d, i, half_window_s);
      if (y < r + margin) {
        guard.check(r - y, r, r, i, -1);
        add_variant_fixed_contact<V>(d, spins, mat, i, 0.0, 1.0, r - y, half_window_s);
      }
      if (x < r + margin) {
        guard.check(r - x, r, r, i, -1);
        add_variant_fixed_contact<V>(d, spins, mat, i, 1.0, 0.0, r - x, half_window_s);
      }
      if (x > walls.width_m - r - margin) {
        guard.check(x - (walls.width_m - r), r, r, i, -1);
        add_variant_fixed_contact<V>(d, spins, mat, i, -1.0, 0.0, x - (walls.width_m - r),
                                     half_window_s);
      }
    });
  }

  // ½ Y ξ² per wall overlap, over every disk.
  template <class Ctx>
  static void add_contact_energy(const Ctx& ctx, double& e) {
    const auto& d = ctx.world.disks;
    const double y = ctx.config.material.normal_stiffness;
    const double width = params_of<Walls>(ctx.config).width_m;
    auto overlap_energy = [&](double xi) { return contact_energy(y, xi); };
    for (std::int32_t i = 0; i < d.size(); ++i) {
      const double r = d.radius[i], x = d.position(0, i), y = d.position(1, i);
      e += overlap_energy(r - y) + overlap_energy(r - x) + overlap_energy(x - (width - r));
    }
  }

  template <class Config>
  static void add_pair_kinds(const Config& c, const SceneMasses& m, std::vector<PairKind>& kinds) {
    kinds.push_back({"disk–floor contact", c.material.normal_stiffness, c.material.normal_damping,
                     m.lightest_disk});
  }
};

}  // namespace sandpile
