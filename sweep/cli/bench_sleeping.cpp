#include "sweep/cli/bench_sleeping.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/measure/drop_measurement.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_file.hpp"
#include "sweep/cli/bench_scenes.hpp"

namespace sandpile::cli {

namespace {

struct DropsCost {
  std::int64_t drops = 0;
  double wall_s = 0;       // engine wall time of the drops
  double simulated_s = 0;  // simulated time they took to settle
  double disk_steps = 0;   // Σ disks integrated per step
  std::int64_t steps = 0;
  std::vector<DropRecord> records;  // the compared drops only: the accuracy of sleeping at N
  void add(const DropsCost& o) {
    drops += o.drops;
    wall_s += o.wall_s;
    simulated_s += o.simulated_s;
    disk_steps += o.disk_steps;
    steps += o.steps;
    records.insert(records.end(), o.records.begin(), o.records.end());
  }
  double per_drop() const { return wall_s / static_cast<double>(drops); }
  double per_simulated_s() const { return wall_s / simulated_s; }
  double mean_awake() const { return disk_steps / static_cast<double>(steps); }
  double mean(double DropRecord::*field) const {
    double sum = 0;
    for (const auto& r : records) sum += r.*field;
    return sum / static_cast<double>(records.size());
  }
  std::string avalanche_sizes() const {
    std::vector<std::int64_t> sizes;
    for (const auto& r : records) sizes.push_back(r.avalanche_size);
    return fmt::format("{}", fmt::join(sizes, ", "));
  }
};

DropsCost run_drops(Runner& runner, std::int64_t drops, bool progress, bool measure) {
  DropsCost c;
  std::optional<DropMeasurement> m;
  if (measure) m.emplace(runner.config());
  for (std::int64_t k = 0; k < drops; ++k) {
    if (m) m->begin_event(runner.world());
    const DropEvent ev = runner.drop_one();
    if (m) c.records.push_back(m->end_event(runner.world(), ev));
    c.drops += 1;
    c.wall_s += ev.wall_s;
    c.simulated_s += static_cast<double>(ev.steps) * runner.dt();
    c.disk_steps += ev.disk_steps;
    c.steps += ev.steps;
    if (progress && (k + 1) % 50 == 0)
      fmt::print(stderr, "bench --sleeping: {} grains in {:.0f} s\n", k + 1, c.wall_s);
  }
  return c;
}

// Grains displaced when the state is left alone for hold_s.
std::int64_t held_displacement(const SceneConfig& c, std::span<const std::byte> state,
                               double hold_s) {
  auto r = make_runner(c);
  r->restore(state);
  const auto before = centres_by_id(r->world());
  r->advance(std::llround(hold_s / r->dt()));
  return count_displaced(before, r->world(), DropMeasurement(c).threshold_m(), -1);
}

// sleep_speed replaces the default sleep speed when given.
SceneConfig sleeping_heap(const SleepingBenchOptions& o, std::optional<double> sleep_speed) {
  SceneConfig c =
      o.scene_file.empty() ? heap_scene(0, o.seed, "gear6") : parse_scene_file(o.scene_file);
  if (o.scene_file.empty()) c.source = "bench:sleeping-heap";
  c.drop.grains = o.grains + o.compare_drops;
  c.seed = o.seed;
  c.effects |= effect_sleeping;
  if (sleep_speed) c.sleep.sleep_speed_m_s = *sleep_speed;
  return c;
}

}  // namespace

void run_sleeping_bench(const SleepingBenchOptions& o) {
  const SceneConfig with_sleep = sleeping_heap(o, std::nullopt);
  // Read before the growth, which may take hours, so that a bad file fails at once.
  SceneConfig compared = with_sleep;
  if (!o.compare_sleep_file.empty()) compared.sleep = parse_scene_file(o.compare_sleep_file).sleep;
  auto grower = make_runner(with_sleep);
  // Progress goes to stderr in either mode: a heap of 1100 grains takes hours to grow.
  const DropsCost grow = run_drops(*grower, o.grains, true, false);
  const std::vector<std::byte> state = grower->checkpoint();
  const auto disks = grower->world().disks.size();

  // The same state continued twice; a sleep speed of 0 wakes every grain on restore.
  const SceneConfig all_awake_heap = sleeping_heap(o, 0);
  auto asleep = make_runner(compared);
  auto awake = make_runner(all_awake_heap);
  awake->restore(state);
  DropsCost sleeping, all_awake;
  std::vector<std::int64_t> hold_awake, hold_sleeping;
  if (o.paired) {
    for (std::int64_t k = 0; k < o.compare_drops; ++k) {
      const std::vector<std::byte> before = awake->checkpoint();
      if (o.hold_s > 0) {
        hold_awake.push_back(held_displacement(all_awake_heap, before, o.hold_s));
        hold_sleeping.push_back(held_displacement(compared, before, o.hold_s));
      }
      asleep->restore(before);
      sleeping.add(run_drops(*asleep, 1, false, true));
      all_awake.add(run_drops(*awake, 1, false, true));
      fmt::print(stderr, "bench --sleeping: compared drop {} of {}\n", k + 1, o.compare_drops);
    }
  } else {
    asleep->restore(state);
    sleeping = run_drops(*asleep, o.compare_drops, false, true);
    all_awake = run_drops(*awake, o.compare_drops, false, true);
  }

  const double per_s_ratio = all_awake.per_simulated_s() / sleeping.per_simulated_s();
  const double per_drop_ratio = all_awake.per_drop() / sleeping.per_drop();
  if (o.json) {
    fmt::print(
        "{{\"grains\": {}, \"disks\": {}, \"grow_wall_s\": {:.3f}, \"grow_simulated_s\": {:.4f}, "
        "\"grow_mean_awake_disks\": {:.1f}, \"compare_drops\": {}, \"paired\": {}, "
        "\"sleeping_wall_per_drop_s\": {:.4f}, "
        "\"awake_wall_per_drop_s\": {:.4f}, \"sleeping_wall_per_simulated_s\": {:.4f}, "
        "\"awake_wall_per_simulated_s\": {:.4f}, \"sleeping_mean_awake_disks\": {:.1f}, "
        "\"awake_mean_awake_disks\": {:.1f}, "
        "\"speedup_per_simulated_s\": {:.2f}, \"speedup_per_drop\": {:.2f}, "
        "\"sleeping_slope_deg\": {:.3f}, \"awake_slope_deg\": {:.3f}, "
        "\"sleeping_slope_fit_deg\": {:.3f}, \"awake_slope_fit_deg\": {:.3f}, "
        "\"sleeping_avalanche_sizes\": [{}], \"awake_avalanche_sizes\": [{}], "
        "\"hold_s\": {}, \"sleeping_hold_displaced\": [{}], \"awake_hold_displaced\": [{}]}}\n",
        o.grains, disks, grow.wall_s, grow.simulated_s, grow.mean_awake(), o.compare_drops,
        o.paired, sleeping.per_drop(), all_awake.per_drop(), sleeping.per_simulated_s(),
        all_awake.per_simulated_s(), sleeping.mean_awake(), all_awake.mean_awake(), per_s_ratio,
        per_drop_ratio, sleeping.mean(&DropRecord::slope_deg),
        all_awake.mean(&DropRecord::slope_deg), sleeping.mean(&DropRecord::slope_fit_deg),
        all_awake.mean(&DropRecord::slope_fit_deg), sleeping.avalanche_sizes(),
        all_awake.avalanche_sizes(), o.hold_s, fmt::join(hold_sleeping, ", "),
        fmt::join(hold_awake, ", "));
    return;
  }
  fmt::print(
      "{}, seed {}: {} grains grown with sleeping in {:.1f} s "
      "({:.1f} s simulated, {:.0f} of {} disks awake on average)\n",
      o.scene_file.empty() ? std::string("composite heap, L/r = 4") : o.scene_file, o.seed,
      o.grains, grow.wall_s, grow.simulated_s, grow.mean_awake(), disks);
  if (o.paired)
    fmt::print(
        "{} further drops with every grain awake, each also run with sleeping from the "
        "same state:\n",
        o.compare_drops);
  else
    fmt::print("{} further drops from that state:\n", o.compare_drops);
  fmt::print("  {:<12} {:>12} {:>22} {:>18} {:>10} {:>10}  {}\n", "", "wall/drop s",
             "wall/simulated second", "disks integrated", "mean Φ", "mean Φ fit",
             "avalanche sizes N_A");
  for (const auto& [name, c] : {std::pair{"sleeping", sleeping}, std::pair{"all awake", all_awake}})
    fmt::print("  {:<12} {:>12.3f} {:>22.2f} {:>18.1f} {:>10.2f} {:>10.2f}  {}\n", name,
               c.per_drop(), c.per_simulated_s(), c.mean_awake(), c.mean(&DropRecord::slope_deg),
               c.mean(&DropRecord::slope_fit_deg), c.avalanche_sizes());
  fmt::print("speed-up of sleeping: {:.2f}x per simulated second, {:.2f}x per drop\n", per_s_ratio,
             per_drop_ratio);
  if (o.hold_s > 0)
    fmt::print(
        "left {} s without a new grain before each drop, the heap displaced {} grains with "
        "sleeping and {} awake\n",
        o.hold_s, fmt::join(hold_sleeping, ", "), fmt::join(hold_awake, ", "));
}

}  // namespace sandpile::cli
