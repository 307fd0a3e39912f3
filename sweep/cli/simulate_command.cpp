// `sandpile simulate SCENE.toml`: one scene, no database. Explicit bodies write a trajectory;
// drop-and-relax writes one measurement record per drop.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/measure/drop_csv.hpp"
#include "engine/measure/drop_measurement.hpp"
#include "engine/measure/slope_lines.hpp"
#include "engine/protocol/grow_pile.hpp"
#include "engine/render/pile_picture.hpp"
#include "engine/render/vtk_writer.hpp"
#include "engine/scene/scene_file.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/cli/trajectory_writer.hpp"

namespace sandpile::cli {

namespace {

struct SimulateOptions {
  std::string scene;
  std::string trajectory;
  std::int64_t every = 100;
  std::string output;
  std::int64_t grains = -1;
  bool quiet = false;
  std::string snapshot;             // picture of the final pile (.png or .svg)
  std::int64_t snapshot_every = 0;  // also one picture every K drops
  std::string vtk;                  // VTK series prefix: PREFIX_dK.vtp and PREFIX.pvd
  std::string colour = "grain";
  int width = 1200;
};

// Pictures and VTK files at chosen drop counts.
class SnapshotWriter {
 public:
  explicit SnapshotWriter(const SimulateOptions& o) : o_(o) {}

  void write(const Runner& runner, const DropMeasurement* measure, bool final_state) {
    if (o_.snapshot.empty() && o_.vtk.empty()) return;
    const auto snap = measure ? snapshot_with_slopes(runner, *measure) : runner.snapshot();
    const bool series =
        o_.snapshot_every > 0 && snap.drop % o_.snapshot_every == 0 && snap.drop > 0;
    if (!o_.snapshot.empty() && (final_state || series) && !snap.x_m.empty()) {
      render::PictureOptions opts;
      opts.width_px = o_.width;
      opts.colour =
          o_.colour == "speed" ? render::ColourMode::by_speed : render::ColourMode::by_grain;
      const auto file = final_state ? o_.snapshot : numbered(o_.snapshot, snap.drop);
      if (auto err = render::write_pile_picture(snap, file, opts))
        throw std::runtime_error(err->message);
    }
    if (!o_.vtk.empty() && (final_state || series)) {
      const auto file = fmt::format("{}_d{:06}.vtp", o_.vtk, snap.drop);
      if (auto err = render::write_vtp(snap, file)) throw std::runtime_error(err->message);
      if (series_.empty() || series_.back().file != file)
        series_.push_back({static_cast<double>(snap.drop), file});
      if (auto err = render::write_pvd(series_, o_.vtk + ".pvd"))
        throw std::runtime_error(err->message);
    }
  }

 private:
  // pile.png → pile_d000100.png
  static std::string numbered(const std::string& path, std::int64_t drop) {
    const auto dot = path.rfind('.');
    return fmt::format("{}_d{:06}{}", path.substr(0, dot), drop,
                       dot == std::string::npos ? "" : path.substr(dot));
  }
  const SimulateOptions& o_;
  std::vector<render::VtkSeriesEntry> series_;
};

struct File {
  std::FILE* f = nullptr;
  bool owned = false;
  explicit File(const std::string& path) {
    if (path.empty() || path == "-") {
      f = stdout;
      return;
    }
    f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", path));
    owned = true;
  }
  ~File() {
    if (owned) std::fclose(f);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
};

void run_explicit(Runner& runner, const SimulateOptions& o) {
  const double until = *runner.config().run_until_s;
  const auto total = static_cast<std::int64_t>(std::ceil(until / runner.dt() - 1e-9));
  std::unique_ptr<File> traj;
  if (!o.trajectory.empty()) {
    traj = std::make_unique<File>(o.trajectory);
    write_trajectory_header(traj->f);
    write_trajectory_rows(traj->f, runner);
  }
  for (std::int64_t done = 0; done < total;) {
    const auto n = std::min<std::int64_t>(o.every, total - done);
    runner.advance(n);
    done += n;
    if (traj) write_trajectory_rows(traj->f, runner);
  }
  SnapshotWriter(o).write(runner, nullptr, true);
  if (!o.quiet)
    fmt::print(stderr, "simulated {:.6g} s in {} steps of {:.4g} s\n", runner.world().time_s,
               runner.steps(), runner.dt());
}

void run_drops(Runner& runner, const SimulateOptions& o) {
  File out(o.output);
  write_drop_csv_header(out.f);
  DropMeasurement measure(runner.config());
  SnapshotWriter snapshots(o);
  const auto n = runner.config().drop.grains;
  std::int64_t k = 0;
  grow_pile(runner, measure, {n, {}}, [&](const GrownDrop& grown) {
    ++k;
    write_drop_csv_row(out.f, grown.record);
    std::fflush(out.f);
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
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run one scene file without a database");
  cmd->add_option("scene", opts->scene, "Scene file (TOML)")->required();
  cmd->add_option("--trajectory", opts->trajectory, "Explicit bodies: write a trajectory CSV here");
  cmd->add_option("--every", opts->every, "Steps between trajectory samples")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--output,-o", opts->output, "Drop-and-relax: per-drop CSV (default stdout)");
  cmd->add_option("--grains", opts->grains, "Override [drop] grains")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet,-q", opts->quiet, "No progress on stderr");
  cmd->add_option("--snapshot", opts->snapshot, "Picture of the final pile (.png or .svg)");
  cmd->add_option("--snapshot-every", opts->snapshot_every,
                  "Also a picture every K drops (FILE_dK.png)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--vtk", opts->vtk, "VTK series: PREFIX_dK.vtp files and PREFIX.pvd (ParaView)");
  cmd->add_option("--colour", opts->colour, "Colour disks by grain or by speed")
      ->check(CLI::IsMember({"grain", "speed"}));
  cmd->add_option("--width", opts->width, "Picture width in pixels")->check(CLI::Range(200, 20000));
  cmd->callback([opts] {
    auto config = parse_scene_file(opts->scene);
    if (opts->grains >= 0) config.drop.grains = opts->grains;
    auto runner = make_runner(config);
    if (config.drops())
      run_drops(*runner, *opts);
    else
      run_explicit(*runner, *opts);
  });
}

}  // namespace sandpile::cli
