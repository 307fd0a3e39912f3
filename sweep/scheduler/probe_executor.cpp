// The explicit-body run: advance in chunks (energy checked between them) up to each sample
// instant, then one more step and interpolate to the instant itself. Instabilities and scene
// errors become a failed outcome with the reason, as in the drop loop.
#include "sweep/scheduler/probe_executor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <time.h>

#include "engine/measure/energy_drift.hpp"
#include "engine/measure/restitution.hpp"
#include "engine/measure/state_interpolation.hpp"
#include "engine/protocol/instability.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/state/snapshot_of.hpp"
#include "sweep/scheduler/step_results.hpp"

namespace sandpile::scheduler {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

// CPU time of this thread: a probe lasts milliseconds to seconds, and on a shared machine its
// wall time measures the other processes as much as the integrator.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

DiskStates states_of(const Runner& runner) {
  return {runner.world().disks.position, runner.world().disks.velocity};
}

double total_energy(Runner& runner) {
  return runner.kinetic_energy() + runner.potential_energy();
}

// Collisions of free disks: bodies 2k and 2k+1 form a pair, far from the other pairs, so
// several contact phases (where in a step a contact begins) are measured in one run. Gravity,
// walls or a platform would change the velocities besides the contact, so only without them
// is restitution measured.
bool is_collision_probe(const SceneConfig& scene) {
  return !scene.bodies.empty() && scene.bodies.size() % 2 == 0 && scene.model == GrainModel::disk &&
         std::all_of(scene.bodies.begin(), scene.bodies.end(),
                     [](const BodySpec& b) { return b.kind == BodySpec::Kind::disk; }) &&
         !scene.has(effect_gravity) && !scene.has(effect_walls) && !scene.has(effect_platform);
}

struct Restitution {
  double measured = nan, analytic = nan;  // means over the pairs
  double error_mean = nan;                // mean of e/e_analytic − 1, signed
  double error_abs_mean = nan, error_abs_max = nan;
  double pairs = 0;
};

// Errors are NaN when a pair is still in contact at the end (run.until too short).
Restitution restitution_of(const SceneConfig& scene, const DiskStates& before, const World& w) {
  Restitution r;
  const Disks& d = w.disks;
  if (d.size() != static_cast<std::int32_t>(scene.bodies.size())) return r;
  double measured = 0, analytic = 0, error = 0, abs_error = 0, worst = 0;
  const std::int32_t pairs = d.size() / 2;
  for (std::int32_t p = 0; p < pairs; ++p) {
    const std::int32_t i = 2 * p, j = 2 * p + 1;
    const double mi = d.mass[i], mj = d.mass[j];
    const double e_analytic = analytic_restitution(scene.material, mi * mj / (mi + mj));
    const bool apart = (d.position.col(j) - d.position.col(i)).norm() > d.radius[i] + d.radius[j];
    const double e = apart ? measured_restitution({before.position.col(i), before.position.col(j),
                                                   before.velocity.col(i), before.velocity.col(j),
                                                   d.velocity.col(i), d.velocity.col(j)})
                           : nan;
    const double err = e / e_analytic - 1;
    measured += e, analytic += e_analytic, error += err, abs_error += std::abs(err);
    worst = std::max(worst, std::abs(err));
    if (!std::isfinite(err)) worst = nan;
  }
  r.pairs = pairs;
  r.measured = measured / pairs, r.analytic = analytic / pairs;
  r.error_mean = error / pairs, r.error_abs_mean = abs_error / pairs, r.error_abs_max = worst;
  return r;
}

class Probe {
 public:
  Probe(const sweep::RunPlan& plan, RunSink& sink) : plan_(plan), sink_(sink) {}

  RunOutcome run(const std::function<bool()>& stop_requested) {
    const auto started = SteadyClock::now();
    RunOutcome outcome;
    try {
      runner_ = make_runner(plan_.scene);
      const double until = *plan_.scene.run_until_s;
      const double dt = runner_->dt();
      const double cpu_start = thread_cpu_s();
      const DiskStates initial = states_of(*runner_);
      EnergyDrift energy(total_energy(*runner_));
      const auto total_steps = static_cast<std::int64_t>(std::ceil(until / dt));
      const std::int64_t chunk = std::max<std::int64_t>(1, total_steps / probe_energy_checks);
      for (int k = 1; k <= probe_samples; ++k) {
        const double instant = until * k / probe_samples;
        // Whole steps that stay at or before the instant (a hair of slack for rounding in t).
        auto whole =
            static_cast<std::int64_t>(std::floor((instant - runner_->world().time_s) / dt + 1e-6));
        while (whole > 0) {
          if (stop_requested()) {
            outcome.kind = OutcomeKind::interrupted;
            outcome.wall_s = outcome.engine_s = seconds_since(started);
            return outcome;
          }
          const std::int64_t n = std::min(whole, chunk);
          runner_->advance(n);
          whole -= n;
          energy.sample(total_energy(*runner_));
        }
        sink_.save_snapshot(sample_at(instant, dt));
      }
      const double cpu = thread_cpu_s() - cpu_start;
      outcome.results = step_results(plan_.scene, dt);
      const double disks = static_cast<double>(runner_->world().disks.size());
      const double steps = static_cast<double>(runner_->steps());
      outcome.results.insert(outcome.results.end(),
                             {
                                 {"probe_time_s", until, "s"},
                                 {"probe_samples", static_cast<double>(probe_samples), "1"},
                                 {"steps_total", steps, "1"},
                                 {"disk_steps_total", steps * disks, "1"},
                                 {"cpu_s", cpu, "s"},
                                 {"energy_initial_J", energy.initial(), "J"},
                                 {"energy_final_J", energy.last(), "J"},
                                 {"energy_drift_rel", energy.final_relative(), "1"},
                                 {"energy_drift_max_rel", energy.max_relative(), "1"},
                             });
      // Only collision probes have a restitution; a pair that never met or is still in
      // contact has none, and storing it as NULL would hide a run.until that is too short.
      if (is_collision_probe(plan_.scene)) {
        const Restitution e = restitution_of(plan_.scene, initial, runner_->world());
        if (!std::isfinite(e.error_abs_max))
          throw std::invalid_argument(fmt::format(
              "a disk pair did not complete its collision by run.until = {} s; lengthen it",
              until));
        outcome.results.insert(outcome.results.end(),
                               {
                                   {"restitution_pairs", e.pairs, "1"},
                                   {"restitution", e.measured, "1"},
                                   {"restitution_analytic", e.analytic, "1"},
                                   {"restitution_error_rel", e.error_mean, "1"},
                                   {"restitution_error_abs_mean", e.error_abs_mean, "1"},
                                   {"restitution_error_abs_max", e.error_abs_max, "1"},
                               });
      }
      outcome.kind = OutcomeKind::finished;
    } catch (const InstabilityError& e) {
      outcome.kind = OutcomeKind::failed;
      outcome.reason =
          fmt::format("instability after {} steps: {}", runner_ ? runner_->steps() : 0, e.what());
    } catch (const SceneError& e) {
      outcome.kind = OutcomeKind::failed;
      outcome.reason = fmt::format("scene: {}", e.what());
    } catch (const std::invalid_argument& e) {
      outcome.kind = OutcomeKind::failed;
      outcome.reason = fmt::format("probe: {}", e.what());
    }
    outcome.wall_s = outcome.engine_s = seconds_since(started);
    return outcome;
  }

 private:
  // The state at `instant`, which lies in [t, t + dt) of the current time t: taken as it is
  // when t is the instant, else interpolated across the next step (which the run then keeps).
  PileSnapshot sample_at(double instant, double dt) {
    PileSnapshot snap = snapshot_of(runner_->world(), runner_->spins(), 0);
    const double t0 = runner_->world().time_s;
    if (std::abs(instant - t0) > 1e-9 * dt) {
      const DiskStates before = states_of(*runner_);
      runner_->advance(1);
      const DiskStates state =
          interpolate_states(before, t0, states_of(*runner_), runner_->world().time_s, instant);
      for (Eigen::Index i = 0; i < state.position.cols(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        snap.x_m[k] = state.position(0, i), snap.y_m[k] = state.position(1, i);
        snap.vx_m_s[k] = state.velocity(0, i), snap.vy_m_s[k] = state.velocity(1, i);
      }
    }
    snap.drop = ++samples_;
    snap.time_s = instant;
    return snap;
  }

  const sweep::RunPlan& plan_;
  RunSink& sink_;
  std::unique_ptr<Runner> runner_;
  std::int64_t samples_ = 0;
};

}  // namespace

RunOutcome execute_probe(const sweep::RunPlan& plan, RunSink& sink,
                         const std::function<bool()>& stop_requested) {
  return Probe(plan, sink).run(stop_requested);
}

}  // namespace sandpile::scheduler
