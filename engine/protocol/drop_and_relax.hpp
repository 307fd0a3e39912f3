// Drop and relax (SPEC 4), one drop event: place a new grain above the heap at rest, integrate
// until every disk has been slower than v_rest for the settle window (and no effect refuses
// the end, as sleeping does while sleepers are not held up), or until the time cap. Sim is a
// Simulation<S>; the protocol uses only its drop interface (place_grain, step, settle_refused,
// end_drop) and what it shows of its state.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_config.hpp"
#include "engine/state/disk_range.hpp"

namespace sandpile {

struct DropAndRelax {
  template <class Sim>
  static DropEvent run(Sim& s, const DropParams& dp) {
    const auto wall0 = std::chrono::steady_clock::now();
    DropEvent ev;
    const auto grain = s.place_grain(heap_top(s.world()));
    ev.drop = s.drops_done();
    const double budget = s.energy_budget();
    const auto check_steps = std::max<std::int64_t>(1, std::llround(dp.check_interval_s / s.dt()));
    const double t0 = s.world().time_s;
    const auto steps0 = s.steps();
    double quiet_since = -1;
    while (s.world().time_s - t0 < dp.max_time_s) {
      for (std::int64_t k = 0; k < check_steps; ++k) {
        s.step();
        ev.disk_steps += static_cast<double>(s.moving_disks().size());
      }
      s.check_energy(budget);
      const double fastest = max_speed(s);
      if (s.watcher())
        s.watcher()({ev.drop, s.world().time_s - t0, s.steps() - steps0, fastest, false});
      if (fastest < dp.v_rest_m_s) {
        if (quiet_since < 0) quiet_since = s.world().time_s;
        if (s.world().time_s - quiet_since >= dp.settle_window_s) {
          if (s.settle_refused()) {
            quiet_since = -1;
            continue;
          }
          ev.settled = true;
          break;
        }
      } else {
        quiet_since = -1;
      }
    }
    const auto loss = s.end_drop(grain);
    ev.settle_time_s = (ev.settled ? quiet_since : s.world().time_s) - t0;
    ev.steps = s.steps() - steps0;
    ev.grains_lost = loss.grains;
    ev.mass_lost_kg = loss.mass_kg;
    ev.new_grain = loss.dropped_grain;
    ev.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (s.watcher()) s.watcher()({ev.drop, s.world().time_s - t0, ev.steps, max_speed(s), true});
    return ev;
  }

 private:
  // The highest point of the heap and the platform, m: the new grain is released above it.
  static double heap_top(const World& w) {
    const auto& d = w.disks;
    double top = w.platform ? w.platform->max_radius() : 0.0;
    if (d.size() > 0)
      top = std::max(top, (d.position.row(1).transpose().array() + d.radius).maxCoeff());
    return top;
  }

  // Resting (sleeping) disks are at rest by construction, so only the moving ones are looked
  // at; a spin counts as the speed of the disk's rim.
  template <class Sim>
  static double max_speed(const Sim& s) {
    const auto& d = s.world().disks;
    double v2 = 0;
    for_each_disk(s.moving_disks(), [&](std::int32_t k) {
      v2 = std::max(v2, d.velocity.col(k).squaredNorm());
      if constexpr (Sim::spinning)
        v2 = std::max(v2, std::pow(s.spins()->omega[k] * d.radius[k], 2));
    });
    return std::sqrt(v2);
  }
};

}  // namespace sandpile
