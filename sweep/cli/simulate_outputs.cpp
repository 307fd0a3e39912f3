#include "sweep/cli/simulate_outputs.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "engine/measure/slope_lines.hpp"
#include "engine/render/particle_dump.hpp"
#include "engine/render/pile_picture.hpp"
#include "sweep/cli/output_path.hpp"

namespace sandpile::cli {

namespace {

// pile.png → pile_d000100.png
std::string numbered(const std::string& path, std::int64_t drop) {
  const auto dot = path.rfind('.');
  return fmt::format("{}_d{:06}{}", path.substr(0, dot), drop,
                     dot == std::string::npos ? "" : path.substr(dot));
}

}  // namespace

void check_simulate_outputs(const SceneConfig& scene, const SimulateOptions& o) {
  const std::string& file = o.scene;
  if (scene.drops()) {
    if (!o.trajectory.empty())
      throw CLI::ValidationError(
          "--trajectory", fmt::format("{} is a drop-and-relax scene ([drop] grains = {}), which "
                                      "writes per-drop records (-o FILE), not a trajectory of "
                                      "explicit bodies",
                                      file, scene.drop.grains));
  } else {
    const auto refuse = [&](const std::string& option, const std::string& what) {
      throw CLI::ValidationError(
          option, fmt::format("{} has explicit bodies ([[body]], [run] until), which drop no "
                              "grains; {}",
                              file, what));
    };
    if (!o.output.empty())
      refuse("--output", "their states go to --trajectory FILE, not to per-drop records");
    if (o.grains) refuse("--grains", "it overrides [drop] grains of a drop-and-relax scene");
    if (o.snapshot_every > 0)
      refuse("--snapshot-every", "--snapshot, --vtk and --dump show their final state");
  }
  if (o.snapshot_every > 0 && o.snapshot.empty() && o.vtk.empty() && o.dump.empty())
    throw CLI::ValidationError("--snapshot-every",
                               "needs --snapshot, --vtk or --dump, the series it writes");
  if (!o.dump.empty() && !render::dump_format_of(o.dump))
    throw CLI::ValidationError(
        "--dump", fmt::format("'{}': a LAMMPS text dump (.dump, .lammpstrj) or extended XYZ "
                              "(.xyz, .extxyz), chosen by the file name",
                              o.dump));
  for (const std::string* path : {&o.output, &o.trajectory, &o.snapshot, &o.vtk, &o.dump})
    make_parent_folders(*path);
}

void SnapshotWriter::write(const Runner& runner, const DropMeasurement* measure, bool final_state) {
  if (o_.snapshot.empty() && o_.vtk.empty() && o_.dump.empty()) return;
  const auto snap = measure ? snapshot_with_slopes(runner, *measure) : runner.snapshot();
  const bool series = o_.snapshot_every > 0 && snap.drop % o_.snapshot_every == 0 && snap.drop > 0;
  if (!final_state && !series) return;
  if (!o_.snapshot.empty() && !snap.x_m.empty()) {
    render::PictureOptions opts;
    opts.width_px = o_.width;
    opts.colour =
        o_.colour == "speed" ? render::ColourMode::by_speed : render::ColourMode::by_grain;
    const auto file = final_state ? o_.snapshot : numbered(o_.snapshot, snap.drop);
    if (auto err = render::write_pile_picture(snap, file, opts))
      throw std::runtime_error(err->message);
  }
  if (!o_.vtk.empty()) {
    const auto file = fmt::format("{}_d{:06}.vtp", o_.vtk, snap.drop);
    if (auto err = render::write_vtp(snap, file)) throw std::runtime_error(err->message);
    if (series_.empty() || series_.back().file != file)
      series_.push_back({static_cast<double>(snap.drop), file});
    if (auto err = render::write_pvd(series_, o_.vtk + ".pvd"))
      throw std::runtime_error(err->message);
  }
  if (!o_.dump.empty()) {
    if (auto err = render::write_dump_frame(snap, o_.dump, dump_frames_ > 0))
      throw std::runtime_error(err->message);
    ++dump_frames_;
  }
}

File::File(const std::string& path) {
  if (path.empty() || path == "-") {
    f = stdout;
    return;
  }
  f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", path));
  owned = true;
}

File::~File() {
  if (owned) std::fclose(f);
}

}  // namespace sandpile::cli
