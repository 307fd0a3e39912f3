// Simulation<S>: the engine for one Scene<...> type. The step is a short list of named stages
// (predict, neighbours, forces, correct, the effects' after-step hooks); the forces are a fold
// over the scene's effects, and every effect not in S is compiled out. Each effect keeps its
// own state (effect_states.hpp) and reaches the running scene through its Stage; what moves is
// the set an effect chooses (sleeping's awake set) or every disk. Drop-and-relax is
// engine/protocol/drop_and_relax.hpp, through the drop interface below.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "engine/effects/grain_loss.hpp"
#include "engine/effects/split_disk_contacts.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/protocol/drop_and_relax.hpp"
#include "engine/protocol/drop_cursor.hpp"
#include "engine/protocol/drop_placement.hpp"
#include "engine/protocol/effect_folds.hpp"
#include "engine/protocol/effect_states.hpp"
#include "engine/protocol/energy_guard.hpp"
#include "engine/protocol/explicit_bodies.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/protocol/simulation_stage.hpp"
#include "engine/protocol/simulation_state.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "engine/scene/scene.hpp"
#include "engine/state/snapshot_of.hpp"

namespace sandpile {

template <class S>
class Simulation final : public Runner {
  using Laws = typename S::Laws;
  static constexpr bool with_platform = S::has_named("platform");
  friend struct SimulationState;
  friend class SimulationStage<Simulation>;

 public:
  using Scene = S;
  static constexpr bool spinning = Laws::needs_rotation;

  using Stage = SimulationStage<Simulation>;  // what a hook may touch

  explicit Simulation(const SceneConfig& config)
      : config_(config),
        integrator_(config.integrator, scene_dt(config)),
        neighbors_(config.skin_fraction * 2 * config.mean_disk_radius_m()),
        placement_(config),
        states_(config, integrator_.dt()) {
    guard_.max_fraction = config.guard.max_overlap_fraction;
    setup_hooks<S>(world_, config_);
    for (const auto& b : config.bodies) {
      add_body(world_, b, config.material.density);
      add_spins(b.angle_rad, b.omega_rad_s);
    }
    disks_changed();
  }

  const SceneConfig& config() const override { return config_; }
  const World& world() const override { return world_; }
  const Spins* spins() const override { return spins_or_null(spins_); }
  double dt() const override { return integrator_.dt(); }
  std::int64_t steps() const override { return steps_; }
  std::int64_t drops_done() const override { return drops_; }

  void advance(std::int64_t n) override {
    const double budget = energy_budget();
    for (std::int64_t k = 0; k < n; ++k) {
      step();
      if ((k + 1) % 1024 == 0) check_energy(budget);
    }
    check_energy(budget);
  }

  DropEvent drop_one() override { return DropAndRelax::run(*this, config_.drop); }
  void cut_drops_on(std::function<bool()> stop) override { cut_request_ = std::move(stop); }
  bool drop_under_way() const override { return drop_.has_value(); }
  void watch_drops(DropWatcher watcher) override { watcher_ = std::move(watcher); }
  using Runner::set_threads;
  void set_threads(int threads, std::size_t min_share) override {
    team_ = std::make_unique<WorkerTeam>(threads, min_share);
  }
  int threads() const override { return team_->size(); }

  double kinetic_energy() const override { return sandpile::kinetic_energy(world_, spins_); }
  double potential_energy() override { return elastic_energy() + field_energy(0.0); }

  PileSnapshot snapshot() const override { return snapshot_of(world_, spins(), drops_); }
  std::size_t memory_bytes() const override { return SimulationState::memory_bytes(*this); }
  std::vector<std::byte> checkpoint() const override { return SimulationState::save(*this); }
  void restore(std::span<const std::byte> state) override { SimulationState::load(*this, state); }

  // The stages of one step.
  void step() {
    // The integrator treats every disk on its own: slices change only who computes what.
    for_slices(*team_, moving_disks(),
               [&](const auto& r) { integrator_.predict(world_.disks, spin_ptr(), r); });
    update_neighbors();
    compute_forces();
    for_slices(*team_, moving_disks(),
               [&](const auto& r) { integrator_.correct(world_.disks, spin_ptr(), r); });
    world_.time_s += dt();
    ++steps_;
    after_step_hooks(states_, Stage(*this));
  }
  double energy_budget() {
    return kinetic_energy() + field_energy(budget_floor_y(world_)) + elastic_energy();
  }
  void check_energy(double budget) const {
    sandpile::check_energy(kinetic_energy(), budget, config_.guard, steps_, world_.time_s);
  }

  // The drop interface (DropAndRelax): the grain placed above `top_m` starts drop n + 1 and
  // is returned; settle_refused() asks the effects whether a drop at rest may end; end_drop()
  // closes it and says what it lost.
  std::int32_t place_grain(double top_m) {
    ++drops_;
    const auto grain = placement_.place(world_, top_m);
    add_spins(0, 0);
    disks_changed();
    begin_drop_hooks(states_, Stage(*this), drops_, grain);
    return grain;
  }
  bool settle_refused() { return settle_refused_hooks(states_, Stage(*this)); }
  GrainLoss end_drop(std::int32_t dropped_grain) {
    GrainLoss tally{0, 0.0, dropped_grain};
    end_drop_hooks(states_, Stage(*this), tally);
    return tally;
  }
  const DropWatcher& watcher() const { return watcher_; }
  std::optional<DropCursor>& drop_cursor() { return drop_; }
  const std::function<bool()>& cut_request() const { return cut_request_; }
  template <class E>
  const StateOf<E>& state_of() const {
    return states_.template of<E>();
  }
  // What the stages visit: the set an effect chooses, or every disk (grain).
  auto moving_disks() const { return moving_disks_of(states_, world_); }
  auto moving_grains() const { return moving_grains_of(states_, world_); }

 private:
  Spins* spin_ptr() { return spins_or_null(spins_); }
  void add_spins(double angle, double omega) {
    if constexpr (spinning) spins_.append_new_disks(world_.disks, angle, omega);
  }
  void disks_changed() {
    integrator_.resize(world_.disks.size(), spinning);
    disks_added_hooks(states_, Stage(*this));
    neighbors_.invalidate();
  }
  void remove_grains(const std::vector<bool>& flags) {
    const auto kept = world_.remove_grains(flags);
    integrator_.compact(kept);
    if constexpr (spinning) spins_.compact(kept);
    grains_removed_hooks(states_, Stage(*this), flags);
  }

  void update_neighbors() {
    const bool rebuilt = neighbors_.update(world_, with_platform, moving_disks(), team_.get());
    if (!neighbors_.positions_finite()) fail_non_finite(steps_, world_.time_s);
    if (!rebuilt) return;
    if (after_rebuild_hooks(states_, Stage(*this))) {
      neighbors_.invalidate();
      neighbors_.update(world_, with_platform, moving_disks());
    }
  }

  void compute_forces() {
    auto hook = contact_hook_of(states_, world_);
    using Ctx = ForceContext<Laws, SceneConfig, decltype(moving_disks()), decltype(moving_grains()),
                             decltype(hook)>;
    Ctx ctx{world_,          spins_, config_, neighbors_,      guard_,          moving_disks(),
            moving_grains(), hook,   *team_,  split_contacts_, integrator_.dt()};
    fold_forces<S>(ctx);
    throw_if_tripped(guard_, steps_, world_.time_s);
  }
  // Energy stored in overlaps and stretched springs: grains spawned overlapping release it.
  double elastic_energy() {
    neighbors_.update(world_, with_platform, moving_disks());
    return fold_elastic_energy<S>(EnergyContext<SceneConfig>{world_, neighbors_, config_});
  }
  double field_energy(double reference_y) const {
    return fold_field_energy<S>(world_, config_.material, reference_y);
  }

  SceneConfig config_;
  World world_;
  [[no_unique_address]] typename Laws::SpinState spins_;
  Integrator integrator_;
  VerletList neighbors_;
  OverlapGuard guard_;
  DropPlacement placement_;
  EffectStates<S> states_;
  std::int64_t steps_ = 0;
  std::int64_t drops_ = 0;
  std::optional<DropCursor> drop_;  // the drop under way, between two of its steps
  DropWatcher watcher_;             // a progress display, if any; called once per rest check
  std::function<bool()> cut_request_;
  std::unique_ptr<WorkerTeam> team_ = std::make_unique<WorkerTeam>(1);
  SplitContactScratch split_contacts_;
};

}  // namespace sandpile
