// Gravity along −y, SPEC 2. First in the effect list, so it is the first term of each disk's
// force sum.
#pragma once

#include <string_view>

#include "engine/parallel/worker_team.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/material.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct Gravity {
  static constexpr std::string_view name = "gravity";

  // Sets each moving disk's force to −m g ŷ: the reset of the force sum and its first term in
  // one pass over the disks (a separate zeroing pass was 7 % of a settled bed's instructions).
  template <class Ctx>
  static void start_forces(Ctx& ctx) {
    auto& d = ctx.world.disks;
    const double g = ctx.config.material.gravity;
    // Component by component: a Vector2d built and stored whole went through the stack, two
    // 8-byte stores read back as one 16-byte load that cannot be forwarded; that stall made
    // this loop a third of a step with two threads.
    double* f = d.force.data();
    const double* m = d.mass.data();
    auto set = [&](const auto& disks) {
      for_each_disk(disks, [&](std::int32_t k) {
        f[2 * k] = 0;
        f[2 * k + 1] = -g * m[k];
      });
    };
    if (ctx.team.shares(ctx.disks.size())) {
      ctx.team.run(ctx.disks.size(),
                   [&](std::size_t b, std::size_t e, int) { set(slice_of(ctx.disks, b, e)); });
    } else if constexpr (covers_all_disks<decltype(ctx.disks)>) {
      d.force.row(0).setZero();
      d.force.row(1) = -g * d.mass.matrix().transpose();
    } else {
      set(ctx.disks);
    }
  }

  // Σ m g (y − reference_y), J.
  static double field_energy(const World& w, const Material& m, double reference_y) {
    const auto& d = w.disks;
    return m.gravity * (d.mass.matrix().transpose() *
                        (d.position.row(1).array() - reference_y).matrix().transpose())
                           .value();
  }
};

}  // namespace sandpile
