#include "sweep/cli/bench_sleeping.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/grow_pile.hpp"
#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_file.hpp"
#include "sweep/cli/bench_scenes.hpp"
#include "sweep/cli/stored_heap.hpp"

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

// Progress on stderr every `progress_every` drops (0: none), naming the drops `what`. The
// records are kept for the compared drops (keep_records), not for the heap's growth.
DropsCost run_drops(Runner& runner, std::int64_t drops, std::int64_t progress_every,
                    std::string_view what, bool keep_records) {
  DropsCost c;
  DropMeasurement measure(runner.config());
  grow_pile(runner, measure, {drops, {}}, [&](const GrownDrop& grown) {
    const DropEvent& ev = grown.event;
    if (keep_records) c.records.push_back(grown.record);
    c.drops += 1;
    c.wall_s += ev.wall_s;
    c.simulated_s += static_cast<double>(ev.steps) * runner.dt();
    c.disk_steps += ev.disk_steps;
    c.steps += ev.steps;
    if (progress_every > 0 && c.drops % progress_every == 0)
      fmt::print(stderr, "bench --sleeping: {} {} in {:.0f} s\n", c.drops, what, c.wall_s);
  });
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

// The heap the compared drops start from, grown here or taken from a store.
struct Heap {
  SceneConfig scene;  // with sleeping, and room for the compared drops
  std::vector<std::byte> state;
  std::int64_t grains = 0;
  std::size_t disks = 0;
  DropsCost grow;  // empty for a stored heap, but for its wall time
  std::string origin;
  std::string run_id;  // of a stored heap
};

SceneConfig with_room(SceneConfig c, std::int64_t grains, std::int64_t compare_drops) {
  c.drop.grains = grains + compare_drops;
  c.effects |= effect_sleeping;
  return c;
}

Heap stored_heap(const SleepingBenchOptions& o) {
  StoredHeap s = load_stored_heap(o.from_db, o.from_run);
  // The state of the sleeping grains is part of the engine's bytes, and restore() refuses
  // bytes of other effects.
  if (!s.scene.has(effect_sleeping))
    throw std::runtime_error(fmt::format(
        "{}: run {} grew without sleeping, and its heap can only be continued without it",
        o.from_db, s.run_id));
  if (!s.warning.empty()) fmt::print(stderr, "bench --sleeping-from: {}\n", s.warning);
  Heap h;
  h.scene = with_room(s.scene, s.drops, o.compare_drops);
  h.state = std::move(s.engine);
  auto probe = make_runner(h.scene);
  probe->restore(h.state);
  // A run stopped inside a drop: the compared drops start from a heap at rest, so that drop is
  // finished first, as the run would have finished it.
  if (probe->drop_under_way()) {
    fmt::print(stderr, "bench --sleeping-from: run {} was stopped inside drop {}; finishing it\n",
               s.run_id.substr(0, 12), s.drops + 1);
    probe->drop_one();
    h.state = probe->checkpoint();
    ++s.drops;
  }
  // As on resume (run_executor.cpp): records and engine must agree on how many drops were made.
  if (probe->drops_done() != s.drops)
    throw std::runtime_error(
        fmt::format("{}: the checkpoint of run {} has {} drop records for {} drops", o.from_db,
                    s.run_id, s.drops, probe->drops_done()));
  h.grains = s.drops;
  h.disks = probe->world().disks.size();
  h.grow.wall_s = s.wall_s;
  h.grow.simulated_s = probe->world().time_s;
  h.origin = fmt::format("run {} of {}", s.run_id.substr(0, 12), o.from_db);
  h.run_id = s.run_id;
  return h;
}

Heap grown_heap(const SleepingBenchOptions& o) {
  SceneConfig c =
      o.scene_file.empty() ? heap_scene(0, o.seed, "gear6") : parse_scene_file(o.scene_file);
  if (o.scene_file.empty()) c.source = "bench:sleeping-heap";
  c.seed = o.seed;
  Heap h;
  h.scene = with_room(c, o.grains, o.compare_drops);
  auto grower = make_runner(h.scene);
  // Progress goes to stderr in either mode: a heap of 1100 grains takes hours to grow.
  h.grow = run_drops(*grower, o.grains, 50, "grains", false);
  h.state = grower->checkpoint();
  h.grains = o.grains;
  h.disks = grower->world().disks.size();
  h.origin = fmt::format(
      "{}, seed {}", o.scene_file.empty() ? std::string("composite heap, L/r = 4") : o.scene_file,
      o.seed);
  return h;
}

}  // namespace

void run_sleeping_bench(const SleepingBenchOptions& o) {
  // Read before the growth, which may take hours, so that a bad file fails at once.
  std::optional<SleepParams> compare_sleep;
  if (!o.compare_sleep_file.empty()) {
    const SceneConfig compare = parse_scene_file(o.compare_sleep_file);
    compare_sleep = params_of<Sleeping>(compare);
  }
  const Heap heap = o.from_db.empty() ? grown_heap(o) : stored_heap(o);
  const DropsCost& grow = heap.grow;
  const std::vector<std::byte>& state = heap.state;

  SceneConfig compared = heap.scene;
  if (compare_sleep) params_of<Sleeping>(compared) = *compare_sleep;
  // The same state continued twice; a sleep speed of 0 wakes every grain on restore.
  SceneConfig all_awake_heap = heap.scene;
  params_of<Sleeping>(all_awake_heap).sleep_speed_m_s = 0;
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
      sleeping.add(run_drops(*asleep, 1, 0, "", true));
      all_awake.add(run_drops(*awake, 1, 0, "", true));
      fmt::print(stderr, "bench --sleeping: compared drop {} of {}\n", k + 1, o.compare_drops);
    }
  } else {
    asleep->restore(state);
    // A compared drop of an 1100-grain heap takes a minute with every grain awake.
    const auto of = [&](std::string_view branch) {
      return fmt::format("of {} compared drops {}", o.compare_drops, branch);
    };
    sleeping = run_drops(*asleep, o.compare_drops, 5, of("with sleeping"), true);
    all_awake = run_drops(*awake, o.compare_drops, 5, of("all awake"), true);
  }

  const double per_s_ratio = all_awake.per_simulated_s() / sleeping.per_simulated_s();
  const double per_drop_ratio = all_awake.per_drop() / sleeping.per_drop();
  // The work ratio, free of the machine's load: disks integrated per simulated second. It
  // leaves out what sleeping itself costs (wake tests, list updates), which the wall-time
  // ratios include.
  const double work_ratio =
      (all_awake.disk_steps / all_awake.simulated_s) / (sleeping.disk_steps / sleeping.simulated_s);
  const bool grown = o.from_db.empty();
  // A stored heap's growth was not watched here: how many disks were awake is unknown.
  const std::string grow_awake = grown ? fmt::format("{:.1f}", grow.mean_awake()) : "null";
  if (o.json) {
    fmt::print(
        "{{\"grains\": {}, \"disks\": {}, \"from_run\": {}, \"grow_wall_s\": {:.3f}, "
        "\"grow_simulated_s\": {:.4f}, "
        "\"grow_mean_awake_disks\": {}, \"compare_drops\": {}, \"paired\": {}, "
        "\"sleeping_wall_per_drop_s\": {:.4f}, "
        "\"awake_wall_per_drop_s\": {:.4f}, \"sleeping_wall_per_simulated_s\": {:.4f}, "
        "\"awake_wall_per_simulated_s\": {:.4f}, \"sleeping_mean_awake_disks\": {:.1f}, "
        "\"awake_mean_awake_disks\": {:.1f}, "
        "\"speedup_per_simulated_s\": {:.2f}, \"speedup_per_drop\": {:.2f}, "
        "\"work_ratio_per_simulated_s\": {:.2f}, "
        "\"sleeping_slope_deg\": {:.3f}, \"awake_slope_deg\": {:.3f}, "
        "\"sleeping_slope_fit_deg\": {:.3f}, \"awake_slope_fit_deg\": {:.3f}, "
        "\"sleeping_avalanche_sizes\": [{}], \"awake_avalanche_sizes\": [{}], "
        "\"hold_s\": {}, \"sleeping_hold_displaced\": [{}], \"awake_hold_displaced\": [{}]}}\n",
        heap.grains, heap.disks, grown ? "null" : fmt::format("\"{}\"", heap.run_id), grow.wall_s,
        grow.simulated_s, grow_awake, o.compare_drops, o.paired, sleeping.per_drop(),
        all_awake.per_drop(), sleeping.per_simulated_s(), all_awake.per_simulated_s(),
        sleeping.mean_awake(), all_awake.mean_awake(), per_s_ratio, per_drop_ratio, work_ratio,
        sleeping.mean(&DropRecord::slope_deg), all_awake.mean(&DropRecord::slope_deg),
        sleeping.mean(&DropRecord::slope_fit_deg), all_awake.mean(&DropRecord::slope_fit_deg),
        sleeping.avalanche_sizes(), all_awake.avalanche_sizes(), o.hold_s,
        fmt::join(hold_sleeping, ", "), fmt::join(hold_awake, ", "));
    return;
  }
  if (grown)
    fmt::print(
        "{}: {} grains grown with sleeping in {:.1f} s "
        "({:.1f} s simulated, {} of {} disks awake on average)\n",
        heap.origin, heap.grains, grow.wall_s, grow.simulated_s, grow_awake, heap.disks);
  else
    fmt::print("{}: {} grains ({} disks), grown by the run in {:.1f} s ({:.1f} s simulated)\n",
               heap.origin, heap.grains, heap.disks, grow.wall_s, grow.simulated_s);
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
  fmt::print(
      "speed-up of sleeping: {:.2f}x per simulated second, {:.2f}x per drop; "
      "{:.2f}x fewer disks integrated per simulated second\n",
      per_s_ratio, per_drop_ratio, work_ratio);
  if (o.hold_s > 0)
    fmt::print(
        "left {} s without a new grain before each drop, the heap displaced {} grains with "
        "sleeping and {} awake\n",
        o.hold_s, fmt::join(hold_sleeping, ", "), fmt::join(hold_awake, ", "));
}

}  // namespace sandpile::cli
