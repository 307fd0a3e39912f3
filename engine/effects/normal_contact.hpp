// Normal contact force between overlapping disks (Eq. 2–4), with the damping along the
// normal, i.e. proportional to the overlap rate (SPEC 8.1), not to |ẋ_i − ẋ_j|. Every scene
// has it. Its law acts in every contact (disk pairs here; platform disks and walls in their
// own effects); the pairs of moving disks are its own loop. [contact] may choose another
// treatment of its onset and release, or the damping as printed (contact_params.hpp); those run
// through their own loops (variant_contacts.hpp), the default through the ones below.
#pragma once

#include <string_view>
#include <vector>

#include "engine/effects/contact_geometry.hpp"
#include "engine/effects/contact_params.hpp"
#include "engine/effects/disk_contact.hpp"
#include "engine/effects/effect_context.hpp"
#include "engine/effects/split_disk_contacts.hpp"
#include "engine/effects/variant_contacts.hpp"
#include "engine/integrate/pair_kind.hpp"
#include "engine/neighbors/overlapping_pairs.hpp"
#include "engine/state/material.hpp"

namespace sandpile {

struct NormalContact {
  static constexpr std::string_view name = "contact";
  static constexpr bool always_on = true;

  using Params = ContactParams;
  static constexpr std::string_view table = contact_table;
  template <class Table>
  static void read(Table& t, Params& p) {
    if (auto k = t.string("crossing", {"step", "resolved"}))
      p.crossing = *k == "resolved" ? ContactCrossing::resolved : ContactCrossing::step;
    if (auto k = t.string("damping", {"normal", "printed"}))
      p.damping = *k == "printed" ? ContactDamping::printed : ContactDamping::normal;
  }

  // F_N = Y ξ − γ m_eff (v_i − v_j)·n. Not clipped at zero, as in the paper and in LAMMPS
  // gran/hooke: the restitution coefficient is then exp(−γ t_c / 2) exactly.
  static void pair_force(const ContactGeometry& g, const Material& m, PairForce& f) {
    f.normal =
        m.normal_stiffness * g.overlap_m - m.normal_damping * g.effective_mass * g.normal_speed;
  }

  // The disk pairs of the Verlet list, through all the scene's pair laws at once.
  template <class Ctx>
  static void add_forces(Ctx& ctx) {
    if (const ContactParams& contact = contact_params_of(ctx.config); !contact.is_default()) {
      with_contact_variant<typename Ctx::Laws>(contact, [&]<class V>() {
        add_variant_disk_contacts<V>(ctx.world.disks, ctx.spins, ctx.config.material,
                                     ctx.neighbors.pairs(), ctx.guard, ctx.contact_hook,
                                     0.5 * ctx.dt_s);
      });
      return;
    }
    if (ctx.team.shares(ctx.neighbors.pairs().size()))
      add_disk_contacts_split<typename Ctx::Laws>(ctx.world.disks, ctx.spins, ctx.config.material,
                                                  ctx.neighbors, ctx.guard, ctx.contact_hook,
                                                  ctx.team, ctx.split_contacts);
    else
      add_disk_contacts<typename Ctx::Laws>(ctx.world.disks, ctx.spins, ctx.config.material,
                                            ctx.neighbors.pairs(), ctx.guard, ctx.contact_hook);
  }

  // ½ Y ξ² per overlapping disk pair.
  template <class Ctx>
  static void add_contact_energy(const Ctx& ctx, double& e) {
    const double y = ctx.config.material.normal_stiffness;
    for_each_disk_overlap(ctx.world, ctx.neighbors,
                          [&](std::int32_t, std::int32_t, const Eigen::Vector2d&, double,
                              double xi) { e += contact_energy(y, xi); });
  }

  template <class Config>
  static void add_pair_kinds(const Config& c, const SceneMasses& m, std::vector<PairKind>& kinds) {
    const auto& mat = c.material;
    kinds.push_back(
        {"disk–disk contact", mat.normal_stiffness, mat.normal_damping, m.lightest_disk / 2});
    // A round disk in a packing: four contacts at once (the floor among them). Composite
    // grains have their own modes of several bonds (GrainSprings).
    if (c.model == GrainModel::disk)
      kinds.push_back({"disk in a packing", 4 * mat.normal_stiffness, 2 * mat.normal_damping,
                       m.lightest_disk, PairKind::Mode::normal, true});
  }
};

}  // namespace sandpile
