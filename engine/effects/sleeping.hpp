// Sleeping: resting grains are not integrated and pairs of two sleeping grains are not
// evaluated, so a drop costs what the grains it disturbs cost (Box2D's sleeping, per grain).
// A grain falls asleep after its disks have all been slower than a threshold for a while; it
// wakes when an awake disk runs into it, leaves it or slides along it fast enough (or, if
// asked, presses on it hard), and the waking spreads as far as the disturbance goes. A drop may
// also end with the whole heap woken (wake_all_every). The effect adds no force: its state
// (SleepState, sleep_state.hpp) is the awake set the engine's stages visit, and it watches
// every contact. Why the defaults are what they are: studies/sleeping/README.md, "The
// parameters and why".
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "engine/effects/sleep_params.hpp"
#include "engine/effects/sleep_state.hpp"

namespace sandpile {

struct Sleeping {
  static constexpr std::string_view name = "sleeping";

  using Params = SleepParams;
  static constexpr std::string_view table = "sleep";
  template <class Table>
  static void read(Table& t, Params& p) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    auto set = [](auto v, auto& out) {
      if (v) out = *v;
    };
    // 0 lets nothing sleep: the same scene integrated in full, the control of a sleeping study.
    set(t.number("speed", 0, inf), p.sleep_speed_m_s);
    set(t.number("time", 0, inf), p.sleep_time_s);
    set(t.number("wake_speed", 0, inf, true), p.wake_speed_m_s);
    set(t.number("leave_speed", 0, inf, true), p.leave_speed_m_s);
    set(t.number("slide_speed", 0, inf, true), p.slide_speed_m_s);
    set(t.number("wake_force", 0, inf), p.wake_force_factor);
    // Below 1: a resting grain with nothing on it is pushed up by exactly its weight, so a
    // fraction of 1 or more could wake it at every settle and the drop would never settle.
    set(t.number("support", 0, 1, false, true), p.support_fraction);
    // Below 1 too: a sleeper left with no contact at all is out of balance by its weight.
    set(t.number("balance", 0, 1, false, true), p.balance_fraction);
    set(t.integer("wake_all_every", 0, 100'000'000), p.wake_all_every);
    set(t.number("refresh_time", 0, inf), p.refresh_time_s);
  }

  using State = SleepState;
  // Sleep checks run at the drop's rest checks.
  template <class Config>
  static State make_state(const Config& c, double dt_s) {
    State s(params_of<Sleeping>(c), c.material.gravity);
    s.check_every(std::max<std::int64_t>(1, std::llround(c.drop.check_interval_s / dt_s)));
    return s;
  }

  // The stages visit the awake set.
  static ListedDisks moving_disks(const State& s) { return s.awake_disk_range(); }
  static ListedGrains moving_grains(const State& s) { return s.awake_grain_range(); }
  static auto contact_hook(State& s, const World& w) {
    return [&s, &w](std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f) {
      s.on_contact(i, j, g, f, w);
    };
  }

  template <class Stage>
  static void disks_added(State& s, Stage& st) {
    s.grow(st.world());
  }
  template <class Stage>
  static void grains_removed(State& s, Stage& st, const std::vector<bool>& removed) {
    s.remove(removed, st.world());
  }
  template <class Stage>
  static void after_step(State& s, Stage& st) {
    s.after_step(st.world(), st.spins(), st.integrator(), st.neighbors(), st.has("platform"),
                 st.step());
  }
  template <class Stage>
  static void begin_drop(State& s, Stage&, std::int64_t drop, std::int32_t) {
    s.begin_drop(drop);
  }
  // Refuses the end of the drop while the refresh time runs or after sleepers woke (the settle
  // window then starts again).
  template <class Stage>
  static bool settle_refused(State& s, Stage& st) {
    const auto r = s.settle_check(st.world(), st.spins(), st.config().material.normal_stiffness,
                                  st.has("walls"));
    if (r == State::Settle::woken) st.neighbors().invalidate();
    return r != State::Settle::ok;
  }
  template <class Stage, class Tally>
  static void end_drop(State& s, Stage&, Tally&) {
    s.end_drop();
  }

  // Checkpoint: which grains sleep and since when each awake one has been quiet.
  template <class St, class Archive>
  static void describe(St& s, Archive& a) {
    a.vector(s.grain_asleep());
    a.vector(s.quiet_since());
  }
  template <class Stage>
  static void restored(State& s, Stage& st) {
    s.restored(st.world(), st.spins());
  }
  // Inside a drop, also the awake lists in their order, the holds and the refresh.
  template <class St, class Archive>
  static void describe_drop(St& s, Archive& a) {
    State::describe_drop(s, a);
  }
};

}  // namespace sandpile
