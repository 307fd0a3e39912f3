// The sleep state of a scene with sleeping (sleeping.hpp): which grains sleep, the awake set
// the engine's stages visit (awake_disks(), awake_grains()), the wake tests on contacts and at
// the end of a drop, and the one place where a disk's state changes as it falls asleep or
// wakes (fall_asleep, wake).
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "engine/effects/contact_geometry.hpp"
#include "engine/effects/sleep_params.hpp"
#include "engine/integrate/integrator.hpp"
#include "engine/neighbors/verlet_list.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

class SleepState {
 public:
  SleepState(const SleepParams& p, double gravity_m_s2) : params_(p), gravity_(gravity_m_s2) {}

  const SleepParams& params() const { return params_; }
  const std::vector<std::int32_t>& awake_disks() const { return awake_disks_; }
  const std::vector<std::int32_t>& awake_grains() const { return awake_grains_; }
  // The awake set as the ranges the stages take.
  ListedDisks awake_disk_range() const { return {&awake_disks_, &disk_asleep_}; }
  ListedGrains awake_grain_range() const { return {&awake_grains_}; }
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
  // Inline for the test that leaves most contacts at once (both disks awake): a call per
  // contact spilled the pair's force to the stack on the settled heap.
  void on_contact(std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f,
                  const World& w) {
    if ((disk_asleep_[static_cast<std::size_t>(i)] != 0) ==
        (disk_asleep_[static_cast<std::size_t>(j)] != 0))
      return;
    on_awake_sleeper_contact(i, j, g, f, w);
  }
  // Wakes the grains hit during this step; returns true if any woke, and woken_disks() then
  // lists their disks (for VerletList::add_woken).
  bool apply_wakes(World& w, Spins* spins);
  const std::vector<std::int32_t>& woken_disks() const { return woken_disks_; }
  // Wakes the sleeping grains that their contacts (other grains, platform, a wall floor at
  // y = 0) do not hold up (support_fraction) or, if balance_fraction is set, leave out of
  // balance. One O(N) pass (a full pair search of its own), made when a drop is about to be
  // called settled. Returns true if any woke.
  //
  // With balance_fraction set, the woken grains stay awake until release_holds(), at the end
  // of the drop. A grain that has taken up a load presses it onto the sleepers under it and
  // lifts off those above; were it to fall asleep again at once, the load would go back and
  // forth between sleeping layers one check at a time, and the drop would not settle before
  // its time cap.
  bool wake_unbalanced(World& w, Spins* spins, double stiffness, bool wall_floor);
  void release_holds() { std::fill(held_.begin(), held_.end(), 0); }
  // Wakes every sleeping grain (wake_all_every); returns true if any woke.
  bool wake_all(World& w, Spins* spins);
  // Until this simulated time (s) no grain falls asleep: the refresh_time after a refresh.
  void stay_awake_until(double t_s) { awake_until_ = t_s; }

  // The engine's step and drop, in the order they call these.
  // Sleep checks run every this many steps (the drop's check interval).
  void check_every(std::int64_t steps) { check_steps_ = steps; }
  // After each step: grains hit during it wake for the next, and at every check the quiet ones
  // fall asleep. The neighbour list follows incrementally: a full rebuild at every wake or
  // sleep would make each such event cost O(N), and they come every few steps while an impact
  // spreads.
  void after_step(World& w, Spins* spins, Integrator& integ, VerletList& neighbors,
                  bool with_platform, std::int64_t step);
  // At the start of drop n: whether it ends with a refresh (wake_all_every).
  void begin_drop(std::int64_t n) {
    refresh_due_ = params_.wake_all_every > 0 && n % params_.wake_all_every == 0;
  }
  // When every disk has rested a settle window: ok, or wait (the refresh time runs), or woken
  // (the refresh, or sleepers out of support or balance woke; the awake set changed).
  enum class Settle { ok, wait, woken };
  Settle settle_check(World& w, Spins* spins, double stiffness, bool wall_floor);
  // The state between drops holds no hold and no pending refresh time: a drop cut off by its
  // cap within the refresh time ends it too.
  void end_drop() {
    release_holds();
    stay_awake_until(-std::numeric_limits<double>::infinity());
  }

  // Checkpoint state.
  std::vector<std::uint8_t>& grain_asleep() { return grain_asleep_; }
  std::vector<double>& quiet_since() { return quiet_since_; }
  const std::vector<std::uint8_t>& grain_asleep() const { return grain_asleep_; }
  const std::vector<double>& quiet_since() const { return quiet_since_; }
  // After grain_asleep() and quiet_since() were read back. A sleep speed of 0 means nothing
  // may sleep: a state saved with sleeping on continues with every grain awake, which is how
  // the sleeping benchmark compares the two.
  void restored(World& w, Spins* spins);
  void rebuild_lists(const World& w);
  // What a checkpoint inside a drop holds beyond grain_asleep() and quiet_since(), read after
  // restored(): the awake lists in their order (the order of the neighbour searches), the
  // holds, the refresh of this drop. S is SleepState or const SleepState. With a sleep speed
  // of 0 the lists read are dropped, as restored() woke every grain.
  template <class S, class Archive>
  static void describe_drop(S& s, Archive& a) {
    a.tag(0x534C4550u);  // "SLEP"
    auto awake_disks = s.awake_disks_;
    auto awake_grains = s.awake_grains_;
    auto held = s.held_;
    a.vector(awake_disks);
    a.vector(awake_grains);
    a.vector(held);
    a.value(s.wakes_);
    a.value(s.refresh_due_);
    a.value(s.awake_until_);
    if constexpr (!Archive::saving) {
      if (s.params_.sleep_speed_m_s == 0) return;
      s.awake_disks_ = std::move(awake_disks);
      s.awake_grains_ = std::move(awake_grains);
      s.held_ = std::move(held);
    }
  }

 private:
  void wake_request(std::int32_t disk, const World& w);
  // What happens to one disk as its grain falls asleep or wakes. A sleeping disk is at rest and
  // restarts from rest: its force and torque slots, which gathered the reactions of the awake
  // disks touching it while it slept, are cleared as it wakes (Verlet's first half-kick reads
  // them; studies/sleeping/README.md).
  void fall_asleep(std::int32_t disk, World& w, Spins* spins, Integrator& integ);
  void wake(std::int32_t disk, World& w, Spins* spins);
  static void clear_slots(std::int32_t disk, World& w, Spins* spins);
  // The grain's net force (weight included) and torque within balance_fraction. A disk slower
  // than the sleep speed may still vibrate on its stiff contacts with forces of many
  // weights; frozen at such a moment it would keep them.
  bool in_balance(const World& w, const Grain& gr) const;

  SleepParams params_;
  double gravity_;  // m/s², for the weight in the wake test
  std::vector<std::uint8_t> grain_asleep_;
  std::vector<double> quiet_since_;  // s; −1 while the grain moves
  std::vector<std::uint8_t> held_;   // woken by the balance check: kept awake for the drop
  // on_contact when exactly one of the two disks sleeps.
  void on_awake_sleeper_contact(std::int32_t i, std::int32_t j, const ContactGeometry& g,
                                const PairForce& f, const World& w);
  std::vector<std::uint8_t> disk_asleep_;
  std::vector<std::int32_t> awake_disks_, awake_grains_;
  std::vector<std::int32_t> wake_, woken_disks_;
  std::int64_t wakes_ = 0;
  VerletList support_pairs_{0.0};  // wake_unbalanced's own full pair search
  std::int64_t check_steps_ = 1;
  bool refresh_due_ = false;  // this drop ends with a refresh
  // Checkpointed only inside a drop: every drop ends by clearing it.
  double awake_until_ = -std::numeric_limits<double>::infinity();
};

}  // namespace sandpile
