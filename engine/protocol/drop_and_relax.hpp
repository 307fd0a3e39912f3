// Drop and relax (SPEC 4), one drop event: place a new grain above the heap at rest, integrate
// until every disk has been slower than v_rest for the settle window (and, with sleeping, every
// sleeper is held up), or until the time cap. Sim is a Simulation<S>, which lets this protocol
// place grains and read its state.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "engine/effects/sleep_state.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile {

struct DropAndRelax {
  template <class Sim>
  static DropEvent run(Sim& s, const DropParams& dp) {
    const auto wall0 = std::chrono::steady_clock::now();
    DropEvent ev;
    ev.drop = begin(s);
    const double budget = s.energy_budget();
    const auto check_steps = std::max<std::int64_t>(1, std::llround(dp.check_interval_s / s.dt()));
    const double t0 = s.world_.time_s;
    const auto steps0 = s.steps_;
    double quiet_since = -1;
    while (s.world_.time_s - t0 < dp.max_time_s) {
      for (std::int64_t k = 0; k < check_steps; ++k) {
        s.step();
        ev.disk_steps += static_cast<double>(s.moving_disks().size());
      }
      s.check_energy(budget);
      const double fastest = max_speed(s);
      if (s.watcher_)
        s.watcher_({ev.drop, s.world_.time_s - t0, s.steps_ - steps0, fastest, false});
      if (fastest < dp.v_rest_m_s) {
        if (quiet_since < 0) quiet_since = s.world_.time_s;
        if (s.world_.time_s - quiet_since >= dp.settle_window_s) {
          if (settle_refused(s)) {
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
    if constexpr (Sim::sleeping) s.sleep_.end_drop();
    ev.settle_time_s = (ev.settled ? quiet_since : s.world_.time_s) - t0;
    ev.steps = s.steps_ - steps0;
    ev.grains_lost = s.loss_.grains;
    ev.mass_lost_kg = s.loss_.mass_kg;
    ev.new_grain = s.loss_.dropped_grain;
    ev.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (s.watcher_) s.watcher_({ev.drop, s.world_.time_s - t0, ev.steps, max_speed(s), true});
    return ev;
  }

 private:
  // Places the next grain above the heap; returns the drop's number.
  template <class Sim>
  static std::int64_t begin(Sim& s) {
    const auto& d = s.world_.disks;
    double top = s.world_.platform ? s.world_.platform->max_radius() : 0.0;
    if (d.size() > 0)
      top = std::max(top, (d.position.row(1).transpose().array() + d.radius).maxCoeff());
    ++s.drops_;
    s.loss_.start(s.placement_.place(s.world_, top));
    s.add_spins(0, 0);
    s.on_disks_changed();
    if constexpr (Sim::sleeping) s.sleep_.begin_drop(s.drops_);
    return s.drops_;
  }

  // Sleeping disks are at rest by construction, so only the moving ones are looked at; a
  // spin counts as the speed of the disk's rim.
  template <class Sim>
  static double max_speed(const Sim& s) {
    const auto& d = s.world_.disks;
    double v2 = 0;
    for_each_disk(s.moving_disks(), [&](std::int32_t k) {
      v2 = std::max(v2, d.velocity.col(k).squaredNorm());
      if constexpr (Sim::spinning) v2 = std::max(v2, std::pow(s.spins_.omega[k] * d.radius[k], 2));
    });
    return std::sqrt(v2);
  }

  // True when the drop may not end although every disk is at rest: sleeping's end-of-drop
  // wakes (the settle window then starts again).
  template <class Sim>
  static bool settle_refused(Sim& s) {
    if constexpr (Sim::sleeping) {
      const auto r =
          s.sleep_.settle_check(s.world_, s.spin_ptr(), s.config_.material.normal_stiffness,
                                Sim::Scene::template has<Walls>);
      if (r == SleepState::Settle::woken) s.neighbors_.invalidate();
      return r != SleepState::Settle::ok;
    }
    return false;
  }
};

}  // namespace sandpile
