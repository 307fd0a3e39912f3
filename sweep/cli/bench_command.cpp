// `sandpile bench`: disk-steps per second on fixed scenes, measured in this process, and
// optionally LAMMPS on the same box scene in the same run, for the ratio (issue 2, 6).
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <vector>

#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/grow_pile.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/protocol/runner.hpp"
#include "sweep/cli/bench_scenes.hpp"
#include "sweep/cli/bench_sleeping.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/cli/lammps_peer.hpp"
#include "sweep/cli/number_checks.hpp"

namespace sandpile::cli {

namespace {

constexpr std::int64_t max_bench_disks = 1'000'000;

struct BenchOptions {
  std::vector<std::int64_t> disks{1000, 5000, 20000};
  std::int64_t steps = 60000;
  std::int64_t steps2 = 5000;
  std::int64_t heap_grains = 200;
  std::string integrator = "verlet";
  std::string lammps_script;
  bool json = false;
  bool skip_heap = false;
  int threads = 1;
  SleepingBenchOptions sleeping;
};

struct BenchRow {
  std::string scene;
  std::int64_t disks = 0;
  std::string phase;
  std::int64_t steps = 0;
  double seconds = 0;
  double disk_steps_per_s = 0;
  double lammps_disk_steps_per_s = 0;  // 0 when not measured
  double bytes_per_disk = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_box(const BenchOptions& o, std::int64_t n, std::vector<BenchRow>& rows) {
  auto runner = make_runner(box_scene(n, 4928459, o.integrator));
  runner->set_threads(o.threads);
  auto t0 = std::chrono::steady_clock::now();
  runner->advance(o.steps);
  const double s1 = seconds_since(t0);
  const double bytes = static_cast<double>(runner->memory_bytes()) / static_cast<double>(n);
  rows.push_back({"box", n, "run1", o.steps, s1,
                  static_cast<double>(n) * static_cast<double>(o.steps) / s1, 0, bytes});
  if (o.steps2 > 0) {
    t0 = std::chrono::steady_clock::now();
    runner->advance(o.steps2);
    const double s2 = seconds_since(t0);
    rows.push_back({"box", n, "run2", o.steps2, s2,
                    static_cast<double>(n) * static_cast<double>(o.steps2) / s2, 0, bytes});
  }
}

void run_heap(const BenchOptions& o, std::vector<BenchRow>& rows) {
  auto runner =
      make_runner(heap_scene(o.heap_grains, 7, o.integrator == "verlet" ? "gear6" : o.integrator));
  runner->set_threads(o.threads);
  DropMeasurement measure(runner->config());
  double disk_steps = 0, seconds = 0;
  std::int64_t steps = 0;
  grow_pile(*runner, measure, {o.heap_grains, {}}, [&](const GrownDrop& grown) {
    disk_steps += grown.event.disk_steps;
    seconds += grown.event.wall_s;  // the engine's time alone, without the measurement
    steps += grown.event.steps;
  });
  const auto disks = runner->world().disks.size();
  rows.push_back({"heap", disks, "drops", steps, seconds, disk_steps / seconds, 0,
                  static_cast<double>(runner->memory_bytes()) / disks});
}

void print(const std::vector<BenchRow>& rows, const BenchOptions& o) {
  if (o.json) {
    fmt::print("[\n");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      // No LAMMPS figure (no --lammps, or not this scene) is null, not a rate of 0.
      const bool peer = r.lammps_disk_steps_per_s > 0;
      fmt::print(
          "  {{\"scene\": \"{}\", \"disks\": {}, \"phase\": \"{}\", \"steps\": {}, \"seconds\": "
          "{:.4f}, "
          "\"disk_steps_per_s\": {:.4e}, \"lammps_disk_steps_per_s\": {}, \"ratio\": "
          "{}, \"bytes_per_disk\": {:.0f}}}{}\n",
          r.scene, r.disks, r.phase, r.steps, r.seconds, r.disk_steps_per_s,
          peer ? fmt::format("{:.4e}", r.lammps_disk_steps_per_s) : "null",
          peer ? fmt::format("{:.3f}", r.disk_steps_per_s / r.lammps_disk_steps_per_s) : "null",
          r.bytes_per_disk, k + 1 < rows.size() ? "," : "");
    }
    fmt::print("]\n");
    return;
  }
  fmt::print("integrator: {}\n{:<6} {:>7} {:<6} {:>8} {:>9} {:>14} {:>14} {:>7} {:>10}\n",
             o.integrator, "scene", "disks", "phase", "steps", "seconds", "disk-steps/s", "LAMMPS",
             "ratio", "bytes/disk");
  for (const auto& r : rows) {
    const auto lmp =
        r.lammps_disk_steps_per_s > 0 ? fmt::format("{:.3e}", r.lammps_disk_steps_per_s) : "-";
    const auto ratio = r.lammps_disk_steps_per_s > 0
                           ? fmt::format("{:.2f}", r.disk_steps_per_s / r.lammps_disk_steps_per_s)
                           : "-";
    fmt::print("{:<6} {:>7} {:<6} {:>8} {:>9.3f} {:>14.3e} {:>14} {:>7} {:>10.0f}\n", r.scene,
               r.disks, r.phase, r.steps, r.seconds, r.disk_steps_per_s, lmp, ratio,
               r.bytes_per_disk);
  }
}

}  // namespace

void register_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Disk-steps per second on the fixed benchmark scenes");
  // Bounded so that a typo of a few zeros is refused, not met as std::bad_alloc: a million
  // disks is fifty times the largest default and well inside a laptop's memory.
  cmd->add_option("--disks", o->disks, "Disk counts of the box scene")
      ->check(integer_in_range(1, max_bench_disks));
  cmd->add_option("--steps", o->steps, "Steps of run 1 (release, fall, settle)")
      ->check(integer_at_least(1));
  cmd->add_option("--steps2", o->steps2, "Steps of run 2 (settled bed); 0 skips it")
      ->check(integer_at_least(0));
  cmd->add_option("--heap-grains", o->heap_grains, "Grains of the composite heap scene")
      ->check(integer_at_least(1));
  cmd->add_option("--integrator", o->integrator,
                  "gear3..gear6 or verlet (LAMMPS uses velocity Verlet)");
  cmd->add_option(
      "--lammps", o->lammps_script,
      "Also run LAMMPS through this run_bench.sh (e.g. ../shared/peers/lammps/run_bench.sh)");
  cmd->add_flag("--no-heap", o->skip_heap, "Skip the composite heap scene");
  cmd->add_option("--threads", o->threads,
                  "Threads inside each scene's pile (results the same whatever the count)")
      ->check(integer_in_range(1, WorkerTeam::max_threads));
  cmd->add_flag("--json", o->json, "JSON output");
  auto* sleeping =
      cmd->add_option("--sleeping", o->sleeping.grains,
                      "Instead: grow a composite heap of N grains with sleeping, then compare "
                      "further drops from it with sleeping and with every grain awake: their "
                      "cost, Φ and avalanche sizes")
          ->check(integer_at_least(1));
  auto* from = cmd->add_option("--sleeping-from", o->sleeping.from_db,
                               "Instead of growing --sleeping's heap, take it from this store: "
                               "the checkpoint of the run --run, which has not ended, with that "
                               "run's scene")
                   ->check(CLI::ExistingFile)
                   ->excludes(sleeping);
  from->needs(cmd->add_option("--run", o->sleeping.from_run,
                              "With --sleeping-from: the run id, or a unique prefix of it")
                  ->needs(from));
  // This and the two below need --sleeping or --sleeping-from; CLI11's needs() knows only "and".
  auto* compare_drops =
      cmd->add_option("--compare-drops", o->sleeping.compare_drops, "Drops compared after the heap")
          ->check(integer_at_least(1));
  cmd->add_option("--seed", o->sleeping.seed, "Seed of --sleeping's heap")->needs(sleeping);
  cmd->add_option("--scene", o->sleeping.scene_file,
                  "Scene file of --sleeping's heap instead of the built-in one (composite, "
                  "L/r = 4, Gear-6, default thresholds); its grain count and seed are replaced "
                  "and sleeping is added")
      ->check(CLI::ExistingFile)
      ->needs(sleeping);
  auto* paired =
      cmd->add_flag("--paired", o->sleeping.paired,
                    "Continue --sleeping's heap with every grain awake, and run each of its drops "
                    "also with sleeping from the same state, so that the avalanche sizes pair up");
  auto* compare_sleep =
      cmd->add_option("--compare-sleep", o->sleeping.compare_sleep_file,
                      "Scene file whose [sleep] thresholds the compared drops with sleeping use; "
                      "the heap still grows with its own")
          ->check(CLI::ExistingFile);
  default_in_words(
      cmd->add_option("--hold", o->sleeping.hold_s,
                      "With --paired: before each drop, also leave the heap this many seconds "
                      "without a new grain, awake and with sleeping, and count the grains it "
                      "displaces"))
      ->check(positive_number())
      ->needs(paired);
  cmd->callback([o, sleeping, from, compare_drops, paired, compare_sleep] {
    const bool heap = sleeping->count() > 0 || from->count() > 0;
    for (const auto* option : {compare_drops, paired, compare_sleep})
      if (option->count() > 0 && !heap)
        throw CLI::ValidationError(option->get_name(), "needs --sleeping or --sleeping-from");
    if (heap) {
      o->sleeping.json = o->json;
      run_sleeping_bench(o->sleeping);
      return;
    }
    std::vector<BenchRow> rows;
    for (auto n : o->disks) {
      run_box(*o, n, rows);
      if (!o->lammps_script.empty()) {
        const auto peer = run_lammps_peer(o->lammps_script, n, o->steps, o->steps2);
        for (auto& r : rows)
          if (r.scene == "box" && r.disks == n)
            r.lammps_disk_steps_per_s = r.phase == "run1" ? peer.run1 : peer.run2;
      }
    }
    if (!o->skip_heap) run_heap(*o, rows);
    print(rows, *o);
  });
}

}  // namespace sandpile::cli
