// Internal damped springs of composite grains (Eq. 5–6): the four edges and the four spokes,
// damped along the spring axis with m_eff of the pair (SPEC 8.1, 8.3). Composite grains need
// them and round disks have none.
#pragma once

#include <cmath>
#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/integrate/time_step.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/lanes.hpp"
#include "engine/state/material.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct GrainSprings {
  static constexpr std::string_view name = "springs";

  static constexpr std::string_view conflict(const EffectQuery&, GrainModel model) {
    return model == GrainModel::disk
               ? "springs belong to composite grains; round disks (model = \"disk\") have none"
               : "";
  }
  static constexpr std::string_view missing(GrainModel model) {
    return model == GrainModel::composite
               ? "composite grains need \"springs\" to hold their five disks together"
               : "";
  }

  // The springs of the moving grains.
  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    if (ctx.team.shares(ctx.world.springs.size()))
      add_sliced(ctx.world, ctx.config.material, ctx.grains, ctx.team);
    else
      add(ctx.world, ctx.config.material, ctx.grains);
  }

  // F = α (C − d) − γ_sp m_eff ḋ along (x_i − x_j)/d: pushes apart when compressed.
  static void add(World& w, const Material& mat, const AllGrains&) {
    add_range(w, mat, 0, w.springs.size());
  }
  static void add(World& w, const Material& mat, const ListedGrains& grains) {
    add_grains(w, mat, *grains.list, 0, grains.list->size());
  }

  // A grain's springs join its own disks only, and lie together in the list (in grain order),
  // so the grains can be shared out among threads and every disk still gets its springs'
  // forces in the serial order.
  static void add_sliced(World& w, const Material& mat, const AllGrains& grains, WorkerTeam& team) {
    team.run(static_cast<std::size_t>(grains.count), [&](std::size_t b, std::size_t e, int) {
      if (b == e) return;
      const auto& last = w.grains[e - 1];
      add_range(w, mat, static_cast<std::size_t>(w.grains[b].first_spring),
                static_cast<std::size_t>(last.first_spring + last.spring_count));
    });
  }
  static void add_sliced(World& w, const Material& mat, const ListedGrains& grains,
                         WorkerTeam& team) {
    team.run(grains.list->size(),
             [&](std::size_t b, std::size_t e, int) { add_grains(w, mat, *grains.list, b, e); });
  }

  // ½ α (C − d)² per spring.
  template <class Ctx>
  static void add_bond_energy(const Ctx& ctx, double& e) {
    const auto& d = ctx.world.disks;
    const auto& s = ctx.world.springs;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double ext =
          s.rest_length[k] - (d.position.col(s.first[k]) - d.position.col(s.second[k])).norm();
      e += 0.5 * ctx.config.material.spring_stiffness * ext * ext;
    }
  }

  template <class Config>
  static void add_pair_kinds(const Config& c, const SceneMasses& m, std::vector<PairKind>& kinds) {
    if (!std::isfinite(m.lightest_spring_pair)) return;
    const auto& mat = c.material;
    kinds.push_back(
        {"internal spring", mat.spring_stiffness, mat.spring_damping, m.lightest_spring_pair});
    // A disk of a grain is held by several bonds at once, so its fastest mode is faster than
    // any single pair's: a corner has two edges, a spoke that is also a contact, and one
    // outside contact; the centre has four spokes that are also contacts. Gear-6 goes unstable
    // at t_c/20 of the lightest pair without these (measured: energy jumps on landing).
    const double a = mat.spring_stiffness, y = mat.normal_stiffness;
    const double ga = mat.spring_damping, gy = mat.normal_damping;
    const double m_spoke = m.corner * m.centre / (m.corner + m.centre);
    kinds.push_back({"corner disk of a grain", 3 * a + 2 * y,
                     (ga * m.corner + (ga + gy) * m_spoke + gy * m.corner) / m.corner, m.corner,
                     PairKind::Mode::normal, true});
    kinds.push_back({"centre disk of a grain", 4 * (a + y), 4 * (ga + gy) * m_spoke / m.centre,
                     m.centre, PairKind::Mode::normal, true});
  }

 private:
  // The springs of the listed grains list[first] … list[last − 1].
  static void add_grains(World& w, const Material& mat, const std::vector<std::int32_t>& list,
                         std::size_t first, std::size_t last) {
    for (std::size_t a = first; a < last; ++a) {
      const auto& gr = w.grains[static_cast<std::size_t>(list[a])];
      add_range(w, mat, static_cast<std::size_t>(gr.first_spring),
                static_cast<std::size_t>(gr.first_spring + gr.spring_count));
    }
  }
  static void add_range(World& w, const Material& mat, std::size_t first, std::size_t last) {
    auto& d = w.disks;
    const auto& s = w.springs;
    const double* x = d.position.data();
    const double* v = d.velocity.data();
    double* force = d.force.data();
    for (std::size_t k = first; k < last; ++k) {
      const auto i = 2 * static_cast<std::size_t>(s.first[k]),
                 j = 2 * static_cast<std::size_t>(s.second[k]);
      const Lanes2 dx = Lanes2::load(x + i) - Lanes2::load(x + j);
      const double dist = std::sqrt(dot(dx, dx));
      if (!(dist > 0)) continue;  // coincident disks of one grain: no axis, no force
      const Lanes2 n = dx / dist;
      const double rate = dot(Lanes2::load(v + i) - Lanes2::load(v + j), n);
      const double f = mat.spring_stiffness * (s.rest_length[k] - dist) -
                       mat.spring_damping * s.effective_mass[k] * rate;
      (Lanes2::load(force + i) + f * n).store(force + i);
      (Lanes2::load(force + j) - f * n).store(force + j);
    }
  }
};

}  // namespace sandpile
