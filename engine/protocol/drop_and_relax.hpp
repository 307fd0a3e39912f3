// Drop and relax (SPEC 4), one drop event: place a new grain above the heap at rest, integrate
// until every disk has been slower than v_rest for the settle window (and no effect refuses
// the end, as sleeping does while sleepers are not held up), or until the time cap. Sim is a
// Simulation<S>; the protocol uses only its drop interface (place_grain, step, settle_refused,
// end_drop, the drop's cursor and cut request) and what it shows of its state.
//
// A drop may be cut short between two steps (Runner::cut_drops_on): everything the loop keeps
// is in the simulation's DropCursor, so the next call continues from that step, in this process
// or after a checkpoint, and ends the drop with the bits of one never cut.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "engine/protocol/drop_cursor.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/protocol/stop_poll.hpp"
#include "engine/scene/scene_config.hpp"
#include "engine/state/disk_range.hpp"

namespace sandpile {

struct DropAndRelax {
  template <class Sim>
  static DropEvent run(Sim& s, const DropParams& dp) {
    const auto wall0 = std::chrono::steady_clock::now();
    auto& under_way = s.drop_cursor();
    if (!under_way) under_way = release(s);
    DropCursor& c = *under_way;
    StopPoll poll(s.cut_request());
    const auto check_steps = std::max<std::int64_t>(1, std::llround(dp.check_interval_s / s.dt()));
    bool settled = false;
    // A drop cut inside a rest-check interval finishes that interval before the cap is asked.
    while (c.batch_steps > 0 || s.world().time_s - c.release_time_s < dp.max_time_s) {
      for (; c.batch_steps < check_steps; ++c.batch_steps) {
        if (poll.stop()) return cut(s, c, wall0);
        s.step();
        c.disk_steps += static_cast<double>(s.moving_disks().size());
      }
      c.batch_steps = 0;
      s.check_energy(c.energy_budget_j);
      const double fastest = max_speed(s);
      if (s.watcher())
        s.watcher()({c.drop, s.world().time_s - c.release_time_s, s.steps() - c.release_step,
                     fastest, false});
      if (fastest < dp.v_rest_m_s) {
        if (c.quiet_since_s < 0) c.quiet_since_s = s.world().time_s;
        if (s.world().time_s - c.quiet_since_s >= dp.settle_window_s) {
          if (s.settle_refused()) {
            c.quiet_since_s = -1;
            continue;
          }
          settled = true;
          break;
        }
      } else {
        c.quiet_since_s = -1;
      }
    }
    const DropCursor done = c;
    under_way.reset();
    DropEvent ev;
    ev.drop = done.drop;
    ev.settled = settled;
    ev.disk_steps = done.disk_steps;
    const auto loss = s.end_drop(done.grain);
    ev.settle_time_s = (settled ? done.quiet_since_s : s.world().time_s) - done.release_time_s;
    ev.steps = s.steps() - done.release_step;
    ev.grains_lost = loss.grains;
    ev.mass_lost_kg = loss.mass_kg;
    ev.new_grain = loss.dropped_grain;
    ev.wall_s = done.wall_s + seconds_since(wall0);
    if (s.watcher())
      s.watcher()({ev.drop, s.world().time_s - done.release_time_s, ev.steps, max_speed(s), true});
    return ev;
  }

 private:
  // The release of a new grain: the drop's start.
  template <class Sim>
  static DropCursor release(Sim& s) {
    DropCursor c;
    c.grain = s.place_grain(heap_top(s.world()));
    c.drop = s.drops_done();
    c.energy_budget_j = s.energy_budget();
    c.release_time_s = s.world().time_s;
    c.release_step = s.steps();
    return c;
  }

  template <class Sim>
  static DropEvent cut(const Sim& s, DropCursor& c, std::chrono::steady_clock::time_point wall0) {
    c.wall_s += seconds_since(wall0);
    DropEvent ev;
    ev.drop = c.drop;
    ev.cut = true;
    ev.steps = s.steps() - c.release_step;
    ev.disk_steps = c.disk_steps;
    return ev;
  }

  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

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
