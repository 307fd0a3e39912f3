// Simulation<S>: the engine for one Scene<...> type. The step is a short list of named stages
// (predict, neighbours, forces, correct); every effect not in S is compiled out.
#pragma once

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "engine/effects/disk_contact.hpp"
#include "engine/effects/sleeping.hpp"
#include "engine/integrate/time_step.hpp"
#include "engine/protocol/drop_placement.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_energy.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/state/byte_codec.hpp"
#include "engine/state/grain_builder.hpp"
#include "engine/state/snapshot_of.hpp"

namespace sandpile {

template <class S>
class Simulation final : public Runner {
  using Laws = typename S::Laws;
  static constexpr bool spinning = Laws::needs_rotation;
  static constexpr bool sleeping = S::template has<Sleeping>;

 public:
  explicit Simulation(const SceneConfig& config)
      : config_(config),
        integrator_(config.integrator, choose_dt(config)),
        neighbors_(config.skin_fraction * 2 * mean_radius(config)),
        placement_(config),
        sleep_(make_sleep_state(config)) {
    guard_.max_fraction = config.guard.max_overlap_fraction;
    if constexpr (S::template has<PlatformContact>)
      world_.platform.emplace(config.platform, 0.0, Rng(config.seed, RngStream::platform));
    for (const auto& b : config.bodies) add_body(b);
    on_disks_changed();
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
  double drop_axis_x() const override { return 0.0; }

  void advance(std::int64_t n) override {
    const double budget = energy_budget();
    for (std::int64_t k = 0; k < n; ++k) {
      step();
      if ((k + 1) % 1024 == 0) check_energy(budget);
    }
    check_energy(budget);
  }

  DropEvent drop_one() override {
    const auto wall0 = std::chrono::steady_clock::now();
    DropEvent ev;
    ev.drop = ++drops_;
    lost_grains_ = 0;
    lost_mass_ = 0;
    dropped_grain_ = placement_.place(world_, top_of_heap());
    if constexpr (spinning) {
      for (auto k = static_cast<std::int32_t>(spins_.omega.size()); k < world_.disks.size(); ++k)
        spins_.append(0.5 * world_.disks.mass[k] * world_.disks.radius[k] * world_.disks.radius[k]);
    }
    on_disks_changed();
    const double budget = energy_budget();
    const auto& dp = config_.drop;
    const auto check_steps = std::max<std::int64_t>(1, std::llround(dp.check_interval_s / dt()));
    const double t0 = world_.time_s;
    double quiet_since = -1;
    const auto steps0 = steps_;
    bool refresh_due = false;
    if constexpr (sleeping) {
      const auto every = sleep_.params().wake_all_every;
      refresh_due = every > 0 && drops_ % every == 0;
    }
    while (world_.time_s - t0 < dp.max_time_s) {
      for (std::int64_t k = 0; k < check_steps; ++k) {
        step();
        ev.disk_steps +=
            static_cast<double>(awake_list() ? awake_list()->size() : world_.disks.size());
      }
      check_energy(budget);
      const double fastest = max_speed();
      if (watcher_) watcher_({ev.drop, world_.time_s - t0, steps_ - steps0, fastest, false});
      if (fastest < dp.v_rest_m_s) {
        if (quiet_since < 0) quiet_since = world_.time_s;
        if (world_.time_s - quiet_since >= dp.settle_window_s) {
          if constexpr (sleeping) {
            // A full settle window after the refresh time, in which its grains fall asleep.
            if (world_.time_s < sleep_.awake_until()) {
              quiet_since = -1;
              continue;
            }
            // The refresh comes first: the grains it sets moving must settle within this drop.
            if (refresh_due) {
              refresh_due = false;
              if (sleep_.wake_all(world_)) {
                sleep_.stay_awake_until(world_.time_s + sleep_.params().refresh_time_s);
                neighbors_.invalidate();
                quiet_since = -1;
                continue;
              }
            }
            if (sleep_.wake_unbalanced(world_, config_.material.normal_stiffness,
                                       S::template has<Walls>, balance_pairs_)) {
              neighbors_.invalidate();
              quiet_since = -1;
              continue;
            }
          }
          ev.settled = true;
          break;
        }
      } else {
        quiet_since = -1;
      }
    }
    if constexpr (sleeping) {
      sleep_.release_holds();
      // A drop cut off by its cap within the refresh time ends it too: the state between drops
      // (the checkpoint) holds no pending refresh time.
      sleep_.stay_awake_until(-std::numeric_limits<double>::infinity());
    }
    ev.settle_time_s = (ev.settled ? quiet_since : world_.time_s) - t0;
    ev.steps = steps_ - steps0;
    ev.grains_lost = lost_grains_;
    ev.mass_lost_kg = lost_mass_;
    ev.new_grain = dropped_grain_;
    ev.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (watcher_) watcher_({ev.drop, world_.time_s - t0, ev.steps, max_speed(), true});
    return ev;
  }

  void watch_drops(DropWatcher watcher) override { watcher_ = std::move(watcher); }

  double kinetic_energy() const override {
    const auto& d = world_.disks;
    double e =
        0.5 *
        (d.mass.matrix().transpose() * d.velocity.colwise().squaredNorm().transpose()).value();
    if constexpr (spinning) e += 0.5 * (spins_.omega.square() / spins_.inv_inertia).sum();
    return e;
  }

  PileSnapshot snapshot() const override {
    return snapshot_of(world_, spins(), drops_, drop_axis_x());
  }

  std::size_t memory_bytes() const override {
    const auto& d = world_.disks;
    std::size_t b =
        sizeof(double) *
            static_cast<std::size_t>(d.position.size() + d.velocity.size() + d.force.size() +
                                     d.radius.size() + d.mass.size() + d.inv_mass.size()) +
        sizeof(std::int32_t) * d.grain.capacity() + sizeof(Grain) * world_.grains.capacity() +
        world_.springs.size() * (2 * sizeof(std::int32_t) + 2 * sizeof(double));
    for (const auto* h : {&integrator_.translation_history(), &integrator_.rotation_history()})
      for (const auto& v : h->higher) b += sizeof(double) * v.capacity();
    if constexpr (spinning) b += sizeof(double) * 4 * static_cast<std::size_t>(spins_.omega.size());
    return b + neighbors_.memory_bytes();
  }

  std::vector<std::byte> checkpoint() const override {
    ByteWriter out;
    out.tag(checkpoint_tag);
    out.value<std::uint32_t>(S::names.size());
    world_.save(out);
    if constexpr (spinning) {
      out.eigen(spins_.angle);
      out.eigen(spins_.omega);
      out.eigen(spins_.torque);
      out.eigen(spins_.inv_inertia);
    }
    for (const auto* h : {&integrator_.translation_history(), &integrator_.rotation_history()}) {
      out.value<std::uint64_t>(h->higher.size());
      for (const auto& v : h->higher) out.vector(v);
    }
    out.vector(placement_.size_rng().state());
    out.vector(placement_.placement_rng().state());
    out.value(steps_);
    out.value(drops_);
    if constexpr (sleeping) {
      out.vector(sleep_.grain_asleep_view());
      out.vector(sleep_.quiet_since_view());
    }
    return out.take();
  }

  void restore(std::span<const std::byte> state) override {
    ByteReader in(state);
    in.tag(checkpoint_tag);
    if (in.value<std::uint32_t>() != S::names.size())
      throw std::runtime_error("checkpoint: effects differ from the scene");
    world_.load(in);
    if constexpr (spinning) {
      in.eigen(spins_.angle);
      in.eigen(spins_.omega);
      in.eigen(spins_.torque);
      in.eigen(spins_.inv_inertia);
    }
    for (auto* h : {&integrator_.translation_history(), &integrator_.rotation_history()}) {
      h->higher.resize(in.value<std::uint64_t>());
      for (auto& v : h->higher) v = in.vector<double>();
    }
    placement_.size_rng().set_state(in.vector<unsigned char>());
    placement_.placement_rng().set_state(in.vector<unsigned char>());
    steps_ = in.value<std::int64_t>();
    drops_ = in.value<std::int64_t>();
    if constexpr (sleeping) {
      sleep_.grain_asleep() = in.vector<std::uint8_t>();
      sleep_.quiet_since() = in.vector<double>();
      // A sleep speed of 0 means nothing may sleep: a state saved with sleeping on continues
      // with every grain awake, which is how the sleeping benchmark compares the two.
      if (config_.sleep.sleep_speed_m_s == 0) {
        std::fill(sleep_.grain_asleep().begin(), sleep_.grain_asleep().end(), 0);
        std::fill(sleep_.quiet_since().begin(), sleep_.quiet_since().end(), -1.0);
      }
      sleep_.rebuild_lists(world_);
    }
    if (!in.done()) throw std::runtime_error("checkpoint: trailing bytes");
    neighbors_.invalidate();
  }

 private:
  static constexpr std::uint32_t checkpoint_tag = 0x53504B31u;  // "SPK1"
  static double mean_radius(const SceneConfig& c) {
    if (c.model == GrainModel::composite) return c.grain.size_m / c.grain.l_over_r;
    return c.grain.size_m;
  }

  static constexpr double stable_fraction = 0.8;

  static double choose_dt(const SceneConfig& c) {
    const auto kinds = pair_kinds(c);
    if (kinds.empty())
      throw SceneError(c.source, 0, "", "the scene has no bodies and drops no grains");
    std::string limiting;
    const double bound = stability_bound(c.integrator, kinds, &limiting);
    if (c.dt_s) {
      if (!(*c.dt_s > 0))
        throw SceneError(c.source, 0, "scene.dt", "a positive time step in seconds");
      if (*c.dt_s > bound)
        throw SceneError(
            c.source, 0, "scene.dt",
            fmt::format("a step at most {:.4g} s, the stability bound of {} for the {} "
                        "(got {:.4g} s)",
                        bound, c.integrator.name(), limiting, *c.dt_s));
      return *c.dt_s;
    }
    // The derived step never exceeds the stability bound: with the paper's γ_s, the viscous
    // friction of round grains, not their contact time, limits Gear-6 (see time_step.cpp).
    const auto ts = time_step_from_pairs(kinds, c.steps_per_contact);
    return std::min(ts.dt_s, stable_fraction * bound);
  }

  void add_body(const BodySpec& b) {
    const double rho = config_.material.density;
    if (b.kind == BodySpec::Kind::disk) {
      add_round_grain(world_, b.position, b.radius_m, rho, b.velocity);
    } else {
      add_composite_grain(
          world_,
          {b.position, b.side_m, b.side_m / b.l_over_r, b.angle_rad, b.velocity, b.omega_rad_s},
          rho);
    }
    if constexpr (spinning) {
      for (auto k = static_cast<std::int32_t>(spins_.omega.size()); k < world_.disks.size(); ++k)
        spins_.append(0.5 * world_.disks.mass[k] * world_.disks.radius[k] * world_.disks.radius[k],
                      b.angle_rad, b.omega_rad_s);
    }
  }

  void on_disks_changed() {
    integrator_.resize(world_.disks.size(), spinning);
    if constexpr (sleeping) sleep_.grow(world_);
    neighbors_.invalidate();
  }

  static auto make_sleep_state(const SceneConfig& c) {
    if constexpr (sleeping)
      return SleepState(c.sleep, c.material.gravity);
    else
      return NoSleep{};
  }

  // The disks loops visit: the awake ones with sleeping, all otherwise.
  const std::vector<std::int32_t>* awake_list() const {
    if constexpr (sleeping)
      return &sleep_.awake_disks();
    else
      return nullptr;
  }
  const std::vector<std::uint8_t>* asleep_flags() const {
    if constexpr (sleeping)
      return &sleep_.disk_asleep();
    else
      return nullptr;
  }

  Spins* spin_ptr() {
    if constexpr (spinning)
      return &spins_;
    else
      return nullptr;
  }

  // The stages of one step.
  void step() {
    integrator_.predict(world_.disks, spin_ptr(), awake_list());
    update_neighbors();
    compute_forces();
    integrator_.correct(world_.disks, spin_ptr(), awake_list());
    world_.time_s += dt();
    ++steps_;
    if constexpr (sleeping) update_sleep();
  }

  // Grains hit during this step wake for the next; every check interval the quiet ones sleep.
  // The neighbour list follows incrementally: a full rebuild at every wake or sleep would make
  // each such event cost O(N), and they come every few steps while an impact spreads.
  void update_sleep() {
    constexpr bool with_platform = S::template has<PlatformContact>;
    bool changed = false;
    if (sleep_.apply_wakes(world_)) {
      neighbors_.add_woken(world_, with_platform, sleep_.woken_disks(), sleep_.disk_asleep());
      changed = true;
    }
    if (steps_ % sleep_check_steps_ == 0 &&
        sleep_.update(world_, spin_ptr(), integrator_, world_.time_s)) {
      neighbors_.drop_sleeping(sleep_.disk_asleep());
      changed = true;
    }
    if (changed) neighbors_.set_fixed_body_masses(world_, sleep_.disk_asleep());
  }

  void update_neighbors() {
    constexpr bool with_platform = S::template has<PlatformContact>;
    if (!neighbors_.update(world_, with_platform, asleep_flags(), awake_list())) {
      if (!neighbors_.positions_finite()) fail_non_finite();
      return;
    }
    if (!neighbors_.positions_finite()) fail_non_finite();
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
      neighbors_.update(world_, with_platform, asleep_flags(), awake_list());
    }
  }

  bool remove_fallen_grains() {
    const auto fallen = EdgeRemoval::fallen(world_);
    bool any = false;
    for (std::size_t g = 0; g < fallen.size(); ++g)
      if (fallen[g]) {
        any = true;
        ++lost_grains_;
        lost_mass_ += world_.grains[g].mass_kg;
      }
    if (!any) return false;
    if (dropped_grain_ >= 0) {
      const auto g = static_cast<std::size_t>(dropped_grain_);
      dropped_grain_ =
          fallen[g]
              ? -1
              : dropped_grain_ -
                    static_cast<std::int32_t>(std::count(
                        fallen.begin(), fallen.begin() + static_cast<std::ptrdiff_t>(g), true));
    }
    const auto kept = world_.remove_grains(fallen);
    integrator_.compact(kept);
    if constexpr (spinning) spins_.compact(kept);
    if constexpr (sleeping) sleep_.remove(fallen, world_);
    return true;
  }

  void compute_forces() {
    auto& d = world_.disks;
    const auto& mat = config_.material;
    if constexpr (sleeping) {
      // Sleeping disks are not integrated: their force slots may hold anything.
      const auto& awake = sleep_.awake_disks();
      if constexpr (S::template has<Gravity>)
        Gravity::reset_forces(d, mat.gravity, awake);
      else
        for (const auto k : awake) d.force.col(k).setZero();
      if constexpr (spinning)
        for (const auto k : awake) spins_.torque[k] = 0;
      add_disk_contacts<Laws>(
          d, spins_, mat, neighbors_.pairs(), guard_,
          [this](std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f) {
            sleep_.on_contact(i, j, g, f, world_);
          });
      if constexpr (S::template has<GrainSprings>)
        GrainSprings::add(world_, mat, sleep_.awake_grains());
      if constexpr (S::template has<Walls>)
        Walls::add<Laws>(world_, spins_, mat, config_.walls, guard_, ListedDisks{&awake});
    } else {
      if constexpr (S::template has<Gravity>)
        Gravity::reset_forces(d, mat.gravity);
      else
        d.force.setZero();
      if constexpr (spinning) spins_.torque.setZero();
      add_disk_contacts<Laws>(d, spins_, mat, neighbors_.pairs(), guard_);
      if constexpr (S::template has<GrainSprings>) GrainSprings::add(world_, mat);
      if constexpr (S::template has<Walls>)
        Walls::add<Laws>(world_, spins_, mat, config_.walls, guard_, AllDisks{d.size()});
    }
    if constexpr (S::template has<PlatformContact>)
      PlatformContact::add<Laws>(world_, spins_, mat, neighbors_.platform_pairs(), guard_);
    if (guard_.tripped)
      throw InstabilityError(
          InstabilityKind::overlap, steps_, world_.time_s,
          fmt::format(
              "overlap of {:.3g} of the smaller radius between disk {} and {} (guard {:.3g})",
              guard_.fraction, guard_.first,
              guard_.second < 0 ? std::string("a fixed body") : std::to_string(guard_.second),
              guard_.max_fraction));
  }

  [[noreturn]] void fail_non_finite() const {
    throw InstabilityError(InstabilityKind::non_finite, steps_, world_.time_s,
                           "a disk position became NaN or infinite");
  }

  // Sleeping disks are at rest by construction, so only the awake ones are looked at.
  double max_speed() const {
    const auto& d = world_.disks;
    double v2 = 0;
    auto visit = [&](std::int32_t k) {
      v2 = std::max(v2, d.velocity.col(k).squaredNorm());
      if constexpr (spinning) v2 = std::max(v2, std::pow(spins_.omega[k] * d.radius[k], 2));
    };
    if constexpr (sleeping)
      for_each_disk(ListedDisks{&sleep_.awake_disks()}, visit);
    else
      for_each_disk(AllDisks{d.size()}, visit);
    return std::sqrt(v2);
  }

  // Kinetic energy can never exceed what the scene started with plus all the potential
  // energy it could release; far above that, the integration has blown up.
  double energy_budget() {
    const auto& d = world_.disks;
    const double floor_y =
        d.size() > 0 ? d.position.row(1).minCoeff() - 10 * d.radius.maxCoeff() : 0.0;
    return kinetic_energy() + gravitational_energy(floor_y) + elastic_energy();
  }

  // Energy stored in overlaps and stretched springs: grains spawned overlapping release it.
  double elastic_energy() {
    neighbors_.update(world_, S::template has<PlatformContact>, asleep_flags(), awake_list());
    return scene_elastic_energy<S>(world_, neighbors_, config_);
  }

  double gravitational_energy(double floor_y) const {
    if constexpr (S::template has<Gravity>) {
      const auto& d = world_.disks;
      return config_.material.gravity * (d.mass.matrix().transpose() *
                                         (d.position.row(1).array() - floor_y).matrix().transpose())
                                            .value();
    }
    return 0;
  }

 public:
  double potential_energy() override { return elastic_energy() + gravitational_energy(0.0); }

 private:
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

  double top_of_heap() const {
    const auto& d = world_.disks;
    double top = world_.platform ? world_.platform->max_radius() : 0.0;
    if (d.size() > 0)
      top = std::max(top, (d.position.row(1).transpose().array() + d.radius).maxCoeff());
    return top;
  }

  SceneConfig config_;
  World world_;
  [[no_unique_address]] typename Laws::SpinState spins_;
  Integrator integrator_;
  VerletList neighbors_;
  OverlapGuard guard_;
  DropPlacement placement_;
  [[no_unique_address]] std::conditional_t<sleeping, SleepState, NoSleep> sleep_;
  VerletList balance_pairs_{0.0};  // scratch of SleepState::wake_unbalanced
  std::int64_t sleep_check_steps_ =
      std::max<std::int64_t>(1, std::llround(config_.drop.check_interval_s / integrator_.dt()));
  std::int64_t steps_ = 0;
  std::int64_t drops_ = 0;
  std::int64_t lost_grains_ = 0;
  std::int32_t dropped_grain_ = -1;  // index of the grain of the current drop event
  double lost_mass_ = 0;
  DropWatcher watcher_;  // a progress display, if any; called once per rest check
};

}  // namespace sandpile
