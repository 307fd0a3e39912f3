// `sandpile simulate SCENE.toml`: one scene, no database. Explicit bodies write a trajectory;
// drop-and-relax writes one measurement record per drop.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/measure/drop_csv.hpp"
#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/grow_pile.hpp"
#include "engine/parallel/worker_team.hpp"
#include "engine/scene/scene_file.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/cli/drop_progress_line.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/cli/output_file.hpp"
#include "sweep/cli/simulate_outputs.hpp"
#include "sweep/cli/trajectory_writer.hpp"
#include "sweep/scheduler/terminal.hpp"
#include "sweep/study/scene_timing.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::cli {

namespace {

void run_explicit(Runner& runner, const SimulateOptions& o) {
  const double until = *runner.config().run_until_s;
  const auto total = static_cast<std::int64_t>(std::ceil(until / runner.dt() - 1e-9));
  std::unique_ptr<OutputFile> traj;
  if (!o.trajectory.empty()) {
    traj = std::make_unique<OutputFile>(o.trajectory);
    write_trajectory_header(traj->file());
    write_trajectory_rows(traj->file(), runner);
  }
  for (std::int64_t done = 0; done < total;) {
    const auto n = std::min<std::int64_t>(o.every, total - done);
    runner.advance(n);
    done += n;
    if (traj) write_trajectory_rows(traj->file(), runner);
  }
  if (traj) traj->commit();
  SnapshotWriter(o).write(runner, nullptr, true);
  if (!o.quiet)
    fmt::print(stderr, "simulated {:.6g} s in {} steps of {:.4g} s\n", runner.world().time_s,
               runner.steps(), runner.dt());
}

void run_drops(Runner& runner, const SimulateOptions& o) {
  OutputFile out(o.output);
  write_drop_csv_header(out.file());
  DropMeasurement measure(runner.config());
  SnapshotWriter snapshots(o);
  const auto n = runner.config().drop.grains;
  std::int64_t k = 0;
  grow_pile(runner, measure, {n, {}}, [&](const GrownDrop& grown) {
    ++k;
    write_drop_csv_row(out.file(), grown.record);
    out.flush();  // a reader of stdout sees each drop as it ends; a broken one stops it
    if (k < n) snapshots.write(runner, &measure, false);
    if (!o.quiet && k % 10 == 0)
      fmt::print(
          stderr, "drop {}/{}: slope {:.2f}°, {} steps, {:.0f} of {} disks awake on average\n", k,
          n, grown.record.slope_deg, grown.record.steps,
          grown.event.steps > 0 ? grown.event.disk_steps / static_cast<double>(grown.event.steps)
                                : 0.0,
          runner.world().disks.size());
  });
  snapshots.write(runner, &measure, true);
  out.commit();
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run one scene file without a database");
  cmd->add_option("scene", opts->scene, "Scene file (TOML)")->required();
  auto* trajectory = cmd->add_option("--trajectory", opts->trajectory,
                                     "Explicit bodies: write a trajectory CSV here");
  cmd->add_option("--every", opts->every, "Steps between trajectory samples")
      ->check(integer_at_least(1))
      ->needs(trajectory);
  cmd->add_option("--output,-o", opts->output,
                  "Drop-and-relax: per-drop CSV (default stdout); missing folders are made");
  // The scene file's own caps hold on the command line too.
  cmd->add_option("--grains", opts->grains, "Override [drop] grains")
      ->check(integer_in_range(1, max_drop_grains));
  cmd->add_flag("--quiet,-q", opts->quiet, "No progress on stderr");
  cmd->add_flag("--force", opts->force,
                "Write an output even over the scene file or an SQLite file");
  cmd->add_option("--threads", opts->threads,
                  "Threads inside the pile (the same results, bit for bit, whatever the count)")
      ->check(integer_in_range(1, WorkerTeam::max_threads));
  auto* snapshot =
      cmd->add_option("--snapshot", opts->snapshot, "Picture of the final pile (.png or .svg)");
  cmd->add_option("--snapshot-every", opts->snapshot_every,
                  "Also a picture (FILE_dK.png), VTK file and dump frame every K drops")
      ->check(integer_at_least(0));
  cmd->add_option("--vtk", opts->vtk, "VTK series: PREFIX_dK.vtp files and PREFIX.pvd (ParaView)");
  cmd->add_option("--dump", opts->dump,
                  "Particle dump, every frame in this one file: LAMMPS text (.dump, .lammpstrj) "
                  "or extended XYZ (.xyz, .extxyz), for OVITO");
  cmd->add_option("--colour", opts->colour, "Colour disks by grain or by speed")
      ->check(CLI::IsMember({"grain", "speed"}))
      ->needs(snapshot);
  cmd->add_option("--width", opts->width, "Picture width in pixels")
      ->check(CLI::Range(200, 20000))
      ->needs(snapshot);
  cmd->callback([opts] {
    (void)sweep::read_input_file(opts->scene);  // kind and size before the parser reads it
    auto config = parse_scene_file(opts->scene);
    check_simulate_outputs(config, *opts);
    if (opts->grains) config.drop.grains = *opts->grains;
    auto runner = make_runner(config);
    sweep::check_scene_timing(config, runner->dt(), opts->scene);
    runner->set_threads(opts->threads);
    if (config.drops() && !opts->quiet && stderr_takes_escape_codes())
      runner->watch_drops(DropProgressLine(config, stderr));
    if (config.drops())
      run_drops(*runner, *opts);
    else
      run_explicit(*runner, *opts);
  });
}

}  // namespace sandpile::cli
