// Sleeping: resting grains are not integrated and pairs of two sleeping grains are not
// evaluated, so a drop costs what the grains it disturbs cost (Box2D's sleeping, per grain).
// A grain falls asleep after its disks have all been slower than a threshold for a while; it
// wakes when an awake disk runs into it, leaves it or slides along it fast enough (or, if
// asked, presses on it hard), and the waking spreads as far as the disturbance goes, since
// each woken grain can wake its own neighbours. A drop may also end with the whole heap woken
// (wake_all_every), for the loads that grew on sleepers too slowly to wake any.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "engine/effects/contact_geometry.hpp"
#include "engine/integrate/integrator.hpp"
#include "engine/neighbors/verlet_list.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct SleepParams {
  double sleep_speed_m_s = 2e-3;  // a grain whose disks are all slower than this …
  double sleep_time_s = 4e-3;     // … for this long falls asleep
  // An awake disk closing on a sleeping one faster than this wakes it (an impact). Drop for
  // drop, from the same states of two 300-grain heaps, the avalanches that every grain awake
  // starts need it at 1 cm/s: at 5 cm/s, 5 of 6 such avalanches of 10 grains or more did not
  // start, at 1 cm/s 2 of 6 did not, for 1.1–1.2 times the awake disks. It stays above the few
  // mm/s at which an impact's elastic waves rattle a heap (at 5 mm/s they woke most of a
  // 100-grain heap at every drop; studies/sleeping/README.md).
  double wake_speed_m_s = 1e-2;
  // … and so does one leaving it faster than this (its support moving away). At 1 cm/s as
  // well the same drops kept their avalanches no better.
  double leave_speed_m_s = 5e-2;
  // … and so does one sliding along it faster than this. A sleeper is rigid: a grain running
  // down the flank glides over a frozen surface that neither yields nor is dislodged, and the
  // avalanches it would trigger are lost. At 5 cm/s a heap of 300 grains loses its largest
  // avalanches; at 1 cm/s it keeps them (studies/sleeping/README.md).
  double slide_speed_m_s = 1e-2;
  // A normal force above this × the sleeping grain's weight wakes it too; 0 = off. Off by
  // default: a resting grain deep in a heap carries many weights, so any factor would wake
  // every sleeper under an awake grain.
  double wake_force_factor = 0;
  // A drop is settled only when every sleeping grain is held up: a grain whose contacts push
  // it up by less than this × its weight wakes and the drop goes on. A sleeper is a fixed
  // body, so one whose support slid away below leave_speed would otherwise hang in the air.
  // 0 = off.
  double support_fraction = 0.5;
  // Off (0) by default, for its cost (studies/sleeping/README.md). A grain is in balance when
  // its contacts and weight leave a net force of at most this × its weight and a net torque of
  // at most this × its weight × its size. Only a grain in balance falls asleep, and a drop is
  // settled only when every sleeping grain is still in balance: the others wake and stay awake
  // for the rest of the drop. A sleeper is rigid: one loaded after it fell asleep carries the
  // load without passing it on, and one frozen while it vibrates on its stiff contacts keeps
  // forces of up to many weights, so that the heap stores a slope it cannot hold.
  double balance_fraction = 0;
  // Every this many drops, when the drop is about to be called settled, every sleeping grain
  // wakes; 0 = off. A sleeper is rigid and never takes up a load that grows below the wake
  // speeds (the weight of the grains piled on it since), so a large heap stores a slope that
  // free grains do not hold. Awake, the heap passes such loads on within a millisecond. A
  // grain out of balance by more than about 5 % of its weight then moves on (0.05 g × the
  // sleep time of 4 ms is the sleep speed), and the rest fall asleep again. A refresh costs
  // the whole heap for about the settle window. Without it, a 1100-grain heap stored a slope
  // 5° steeper than its grains hold free. With it, one of two seeds still did: that heap lets
  // go by itself once awake, but slower than its grains fall asleep again (refresh_time).
  // Every fifth drop, with the refresh time below, costs about what every drop without it did.
  std::int64_t wake_all_every = 5;
  // After a refresh nothing falls asleep for this long (s), and the drop goes on at least as
  // long; 0 = only the sleep time. Woken for good, the 1100-grain heap of seed 2 that had
  // survived its refreshes let go by itself: 16 disks faster than 1 cm/s after 20 ms, 276
  // after 40 ms, 1511 after 60 ms and 576 grains displaced in 0.4 s. Within the 4 ms sleep
  // time its grains stayed below the sleep speed and fell asleep again, so a refresh shorter
  // than that growth leaves such a heap standing. With 50 ms, seed 2's heap grown to 875
  // grains stood at 20°, and awake drops from it released no more than sleeping ones
  // (studies/sleeping/README.md).
  double refresh_time_s = 0.05;
};

struct Sleeping {
  static constexpr std::string_view name = "sleeping";
  static constexpr bool needs_rotation = false;
};

class SleepState {
 public:
  SleepState(const SleepParams& p, double gravity_m_s2) : params_(p), gravity_(gravity_m_s2) {}

  const SleepParams& params() const { return params_; }
  const std::vector<std::uint8_t>& disk_asleep() const { return disk_asleep_; }
  const std::vector<std::int32_t>& awake_disks() const { return awake_disks_; }
  const std::vector<std::int32_t>& awake_grains() const { return awake_grains_; }
  std::int32_t sleeping_grains() const;

  // New grains (appended since the last call) start awake.
  void grow(const World& w);
  // After World::remove_grains with the same flags.
  void remove(const std::vector<bool>& removed, const World& w);

  // Puts to sleep the grains that have been quiet long enough and are in balance (their disks
  // stop, their history is cleared). Returns true if any fell asleep. w.disks.force must hold
  // this step's forces.
  bool update(World& w, Spins* spins, Integrator& integ, double now_s);

  std::int64_t wakes() const { return wakes_; }  // grains woken so far (diagnostics)

  // The contact hook: an awake disk i hitting, leaving or sliding along sleeping disk j (or
  // the reverse) wakes j's grain.
  void on_contact(std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f,
                  const World& w);
  // Wakes the grains hit during this step; returns true if any woke, and woken_disks() then
  // lists their disks (for VerletList::add_woken).
  bool apply_wakes(const World& w);
  const std::vector<std::int32_t>& woken_disks() const { return woken_disks_; }
  // Wakes the sleeping grains that their contacts (other grains, platform, a wall floor at
  // y = 0) do not hold up (support_fraction) or, if balance_fraction is set, leave out of
  // balance; `all_pairs` is scratch for a full pair search. One O(N) pass, made when a drop is
  // about to be called settled. Returns true if any woke.
  //
  // With balance_fraction set, the woken grains stay awake until release_holds(), at the end
  // of the drop. A grain that has taken up a load presses it onto the sleepers under it and
  // lifts off those above; were it to fall asleep again at once, the load would go back and
  // forth between sleeping layers one check at a time, and the drop would not settle before
  // its time cap.
  bool wake_unbalanced(const World& w, double stiffness, bool wall_floor, VerletList& all_pairs);
  void release_holds() { std::fill(held_.begin(), held_.end(), 0); }
  // Wakes every sleeping grain (wake_all_every); returns true if any woke.
  bool wake_all(const World& w);
  // Until this simulated time (s) no grain falls asleep: the refresh_time after a refresh.
  void stay_awake_until(double t_s) { awake_until_ = t_s; }
  double awake_until() const { return awake_until_; }

  // Checkpoint state.
  const std::vector<std::uint8_t>& grain_asleep_view() const { return grain_asleep_; }
  const std::vector<double>& quiet_since_view() const { return quiet_since_; }
  std::vector<std::uint8_t>& grain_asleep() { return grain_asleep_; }
  std::vector<double>& quiet_since() { return quiet_since_; }
  void rebuild_lists(const World& w);

 private:
  void wake_request(std::int32_t disk, const World& w);
  // The grain's net force (weight included) and torque within balance_fraction. A disk slower
  // than the sleep speed may still vibrate on its stiff contacts with forces of many
  // weights; frozen at such a moment it would keep them.
  bool in_balance(const World& w, const Grain& gr) const;

  SleepParams params_;
  double gravity_;  // m/s², for the weight in the wake test
  std::vector<std::uint8_t> grain_asleep_;
  std::vector<double> quiet_since_;  // s; −1 while the grain moves
  std::vector<std::uint8_t> held_;   // woken by the balance check: kept awake for the drop
  std::vector<std::uint8_t> disk_asleep_;
  std::vector<std::int32_t> awake_disks_, awake_grains_;
  std::vector<std::int32_t> wake_, woken_disks_;
  std::int64_t wakes_ = 0;
  // Not checkpointed: every drop ends by clearing it.
  double awake_until_ = -std::numeric_limits<double>::infinity();
};

// Stands in for SleepState in scenes without sleeping.
struct NoSleep {};

}  // namespace sandpile
