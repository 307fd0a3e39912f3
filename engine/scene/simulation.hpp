// Simulation<S>: the engine for one Scene<...> type. The step is a short list of named stages
// (predict, neighbours, forces, correct); the forces are a fold over the scene's effects, and
// every effect not in S is compiled out. What moves is the awake set with sleeping and every
// disk otherwise (moving_disks()). Drop-and-relax is engine/protocol/drop_and_relax.hpp.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/effects/sleep_state.hpp"
#include "engine/parallel/split_disk_contacts.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/protocol/drop_and_relax.hpp"
#include "engine/protocol/drop_placement.hpp"
#include "engine/protocol/explicit_bodies.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/effect_folds.hpp"
#include "engine/scene/grain_loss.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/simulation_state.hpp"
#include "engine/state/snapshot_of.hpp"

namespace sandpile {

template <class S>
class Simulation final : public Runner {
  using Laws = typename S::Laws;
  static constexpr bool spinning = Laws::needs_rotation;
  static constexpr bool sleeping = S::template has<Sleeping>;
  static constexpr bool with_platform = S::template has<PlatformContact>;
  friend struct SimulationState;
  friend struct DropAndRelax;

 public:
  using Scene = S;
  explicit Simulation(const SceneConfig& config)
      : config_(config),
        integrator_(config.integrator, scene_dt(config)),
        neighbors_(config.skin_fraction * 2 * mean_radius(config)),
        placement_(config),
        sleep_(make_sleep_state(config)) {
    guard_.max_fraction = config.guard.max_overlap_fraction;
    if constexpr (with_platform)
      world_.platform.emplace(config.platform, 0.0, Rng(config.seed, RngStream::platform));
    for (const auto& b : config.bodies) {
      add_body(world_, b, config.material.density);
      add_spins(b.angle_rad, b.omega_rad_s);
    }
    on_disks_changed();
    if constexpr (sleeping)
      sleep_.check_every(std::max<std::int64_t>(
          1, std::llround(config_.drop.check_interval_s / integrator_.dt())));
  }

  const SceneConfig& config() const override { return config_; }
  const World& world() const override { return world_; }
  const Spins* spins() const override {
    if constexpr (spinning)
      return &spins_;
    else
      return nullptr;
  }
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
  void watch_drops(DropWatcher watcher) override { watcher_ = std::move(watcher); }
  using Runner::set_threads;
  void set_threads(int threads, std::size_t min_share) override {
    team_ = std::make_unique<WorkerTeam>(threads, min_share);
  }
  int threads() const override { return team_->size(); }

  double kinetic_energy() const override {
    const auto& d = world_.disks;
    double e =
        0.5 *
        (d.mass.matrix().transpose() * d.velocity.colwise().squaredNorm().transpose()).value();
    if constexpr (spinning) e += 0.5 * (spins_.omega.square() / spins_.inv_inertia).sum();
    return e;
  }
  double potential_energy() override { return elastic_energy() + field_energy(0.0); }

  PileSnapshot snapshot() const override { return snapshot_of(world_, spins(), drops_); }
  std::size_t memory_bytes() const override { return SimulationState::memory_bytes(*this); }
  std::vector<std::byte> checkpoint() const override { return SimulationState::save(*this); }
  void restore(std::span<const std::byte> state) override { SimulationState::load(*this, state); }

  // The stages of one step.
  void step() {
    for_moving_slices([&](const auto& r) { integrator_.predict(world_.disks, spin_ptr(), r); });
    update_neighbors();
    compute_forces();
    for_moving_slices([&](const auto& r) { integrator_.correct(world_.disks, spin_ptr(), r); });
    world_.time_s += dt();
    ++steps_;
    if constexpr (sleeping)
      sleep_.after_step(world_, spin_ptr(), integrator_, neighbors_, with_platform, steps_);
  }
  // Kinetic energy can never exceed what the scene started with plus all the potential
  // energy it could release; far above that, the integration has blown up.
  double energy_budget() {
    const auto& d = world_.disks;
    const double floor_y =
        d.size() > 0 ? d.position.row(1).minCoeff() - 10 * d.radius.maxCoeff() : 0.0;
    return kinetic_energy() + field_energy(floor_y) + elastic_energy();
  }
  void check_energy(double budget) const {
    const double e = kinetic_energy();
    if (!std::isfinite(e)) fail_non_finite();
    const double limit = config_.guard.energy_growth_factor * budget;
    if (budget > 0 && e > limit)
      throw InstabilityError(
          InstabilityKind::energy_blow_up, steps_, world_.time_s,
          fmt::format("kinetic energy {:.3g} J exceeds {:.3g} × the energy budget {:.3g} J", e,
                      config_.guard.energy_growth_factor, budget));
  }

 private:
  static double mean_radius(const SceneConfig& c) {
    return c.model == GrainModel::composite ? c.grain.size_m / c.grain.l_over_r : c.grain.size_m;
  }
  static auto make_sleep_state(const SceneConfig& c) {
    if constexpr (sleeping)
      return SleepState(c.sleep, c.material.gravity);
    else
      return NoSleep{};
  }

  // What the stages visit: the awake set with sleeping, every disk (grain) otherwise.
  auto moving_disks() const {
    if constexpr (sleeping)
      return sleep_.awake_disk_range();
    else
      return AllDisks{world_.disks.size()};
  }
  auto moving_grains() const {
    if constexpr (sleeping)
      return sleep_.awake_grain_range();
    else
      return AllGrains{world_.grain_count()};
  }
  // Calls f with the moving disks, or with each thread's slice of them: the integrator treats
  // every disk on its own, so slices change nothing but who computes what.
  template <class F>
  void for_moving_slices(F&& f) {
    const auto moving = moving_disks();
    if (!team_->shares(moving.size())) {
      f(moving);
      return;
    }
    team_->run(moving.size(),
               [&](std::size_t b, std::size_t e, int) { f(slice_of(moving, b, e)); });
  }
  Spins* spin_ptr() {
    if constexpr (spinning)
      return &spins_;
    else
      return nullptr;
  }

  // Spins of the disks appended since the last call, I = m r²/2.
  void add_spins(double angle, double omega) {
    if constexpr (spinning) {
      const auto& d = world_.disks;
      for (auto k = static_cast<std::int32_t>(spins_.omega.size()); k < d.size(); ++k)
        spins_.append(0.5 * d.mass[k] * d.radius[k] * d.radius[k], angle, omega);
    }
  }
  void on_disks_changed() {
    integrator_.resize(world_.disks.size(), spinning);
    if constexpr (sleeping) sleep_.grow(world_);
    neighbors_.invalidate();
  }

  void update_neighbors() {
    const bool rebuilt = neighbors_.update(world_, with_platform, moving_disks(), team_.get());
    if (!neighbors_.positions_finite()) fail_non_finite();
    if (!rebuilt) return;
    bool changed = false;
    if constexpr (S::template has<EdgeRemoval>) changed = remove_fallen_grains();
    if constexpr (with_platform) {
      if (world_.disks.size() > 0) {
        const auto& x = world_.disks.position.row(0);
        changed = world_.platform->cover(x.minCoeff(), x.maxCoeff()) || changed;
      }
    }
    if (changed) {
      neighbors_.invalidate();
      neighbors_.update(world_, with_platform, moving_disks());
    }
  }

  bool remove_fallen_grains() {
    const auto fallen = EdgeRemoval::fallen(world_);
    if (std::find(fallen.begin(), fallen.end(), true) == fallen.end()) return false;
    loss_.count(world_, fallen);
    const auto kept = world_.remove_grains(fallen);
    integrator_.compact(kept);
    if constexpr (spinning) spins_.compact(kept);
    if constexpr (sleeping) sleep_.remove(fallen, world_);
    return true;
  }

  // The forces are a fold over the scene's effects; sleeping watches every contact.
  void compute_forces() {
    auto hook = contact_hook();
    using Ctx = ForceContext<Laws, SceneConfig, decltype(moving_disks()), decltype(moving_grains()),
                             decltype(hook)>;
    Ctx ctx{world_,         spins_,          config_, neighbors_, guard_,
            moving_disks(), moving_grains(), hook,    *team_,     split_contacts_};
    fold_forces<S>(ctx);
    throw_if_tripped(guard_, steps_, world_.time_s);
  }
  auto contact_hook() {
    if constexpr (sleeping)
      return [this](std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f) {
        sleep_.on_contact(i, j, g, f, world_);
      };
    else
      return NoContactHook{};
  }

  [[noreturn]] void fail_non_finite() const {
    throw InstabilityError(InstabilityKind::non_finite, steps_, world_.time_s,
                           "a disk position became NaN or infinite");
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
  [[no_unique_address]] std::conditional_t<sleeping, SleepState, NoSleep> sleep_;
  std::int64_t steps_ = 0;
  std::int64_t drops_ = 0;
  GrainLoss loss_;
  DropWatcher watcher_;  // a progress display, if any; called once per rest check
  std::unique_ptr<WorkerTeam> team_ = std::make_unique<WorkerTeam>(1);
  SplitContactScratch split_contacts_;
};

}  // namespace sandpile
