// Internal damped springs of composite grains (Eq. 5–6): the four edges and the four spokes,
// damped along the spring axis with m_eff of the pair (SPEC 8.1, 8.3). Composite grains need
// them and round disks have none.
#pragma once

#include <cmath>
#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/integrate/pair_kind.hpp"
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
    for (const auto& gr : w.grains) add_grain(w, mat, gr);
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
      for (std::size_t g = b; g < e; ++g) add_grain(w, mat, w.grains[g]);
    });
  }
  static void add_sliced(World& w, const Material& mat, const ListedGrains& grains,
                         WorkerTeam& team) {
    team.run(grains.list->size(),
             [&](std::size_t b, std::size_t e, int) { add_grains(w, mat, *grains.list, b, e); });
  }

  // Eq. 5: the spring's force along the axis n from its second disk to its first, N; α (C − d)
  // pushes apart a compressed spring, the damping acts on the rate of change of d.
  [[gnu::always_inline]] static double spring_force(const Material& mat, double rest_length_m,
                                                    double effective_mass_kg, double distance_m,
                                                    double rate_m_s) {
    return mat.spring_stiffness * (rest_length_m - distance_m) -
           mat.spring_damping * effective_mass_kg * rate_m_s;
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

  // Whether the grain's springs are the builder's (grain_builder.hpp): the edges c0–c1, c1–c2,
  // c2–c3, c3–c0 and then the spokes c0–m … c3–m, m the fifth disk. The builder is the only
  // maker of springs, and World::remove_grains and World::load keep them as they were, so every
  // grain of eight springs has this layout (tests/engine/state/test_composite_grain.cpp), and
  // the step does not check it.
  static bool builder_layout(const Springs& s, const Grain& gr) {
    if (gr.disk_count != 5 || gr.spring_count != 8) return false;
    const auto f = static_cast<std::size_t>(gr.first_spring);
    const auto d = gr.first_disk;
    for (std::int32_t k = 0; k < 4; ++k) {
      const auto e = f + static_cast<std::size_t>(k);
      if (s.first[e] != d + k || s.second[e] != d + (k + 1) % 4) return false;
      if (s.first[e + 4] != d + k || s.second[e + 4] != d + 4) return false;
    }
    return true;
  }

 private:
  // The springs of the listed grains list[first] … list[last − 1].
  static void add_grains(World& w, const Material& mat, const std::vector<std::int32_t>& list,
                         std::size_t first, std::size_t last) {
    for (std::size_t a = first; a < last; ++a)
      add_grain(w, mat, w.grains[static_cast<std::size_t>(list[a])]);
  }

  static void add_grain(World& w, const Material& mat, const Grain& gr) {
    const auto first = static_cast<std::size_t>(gr.first_spring);
    if (gr.spring_count != 8) {  // any other count takes the general loop (round grains: none)
      add_range(w, mat, first, first + static_cast<std::size_t>(gr.spring_count));
      return;
    }
    // The five disks' forces stay in registers across the eight springs, which add to them
    // in the order of add_range: the same bits. Through memory, each spring's update waited
    // for the store of the one before on the same disk (a third of the springs' time, perf).
    auto& d = w.disks;
    const auto& s = w.springs;
    const double* x = d.position.data() + 2 * static_cast<std::size_t>(gr.first_disk);
    const double* v = d.velocity.data() + 2 * static_cast<std::size_t>(gr.first_disk);
    double* force = d.force.data() + 2 * static_cast<std::size_t>(gr.first_disk);
    Lanes2 f0 = Lanes2::load(force), f1 = Lanes2::load(force + 2), f2 = Lanes2::load(force + 4),
           f3 = Lanes2::load(force + 6), fm = Lanes2::load(force + 8);
    const auto spring = [&](std::size_t k, std::size_t a, std::size_t b, Lanes2 & fa, Lanes2 & fb)
        __attribute__((always_inline)) {
      const Lanes2 dx = Lanes2::load(x + 2 * a) - Lanes2::load(x + 2 * b);
      const double dist = std::sqrt(dot(dx, dx));
      if (!(dist > 0)) return;  // coincident disks of one grain: no axis, no force
      const Lanes2 n = dx / dist;
      const double rate = dot(Lanes2::load(v + 2 * a) - Lanes2::load(v + 2 * b), n);
      const double f = spring_force(mat, s.rest_length[k], s.effective_mass[k], dist, rate);
      fa = fa + f * n;
      fb = fb - f * n;
    };
    spring(first, 0, 1, f0, f1);
    spring(first + 1, 1, 2, f1, f2);
    spring(first + 2, 2, 3, f2, f3);
    spring(first + 3, 3, 0, f3, f0);
    spring(first + 4, 0, 4, f0, fm);
    spring(first + 5, 1, 4, f1, fm);
    spring(first + 6, 2, 4, f2, fm);
    spring(first + 7, 3, 4, f3, fm);
    f0.store(force), f1.store(force + 2), f2.store(force + 4), f3.store(force + 6);
    fm.store(force + 8);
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
      const double f = spring_force(mat, s.rest_length[k], s.effective_mass[k], dist, rate);
      (Lanes2::load(force + i) + f * n).store(force + i);
      (Lanes2::load(force + j) - f * n).store(force + j);
    }
  }
};

}  // namespace sandpile
