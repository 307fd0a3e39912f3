#include "sweep/cli/simulate_outputs.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "engine/measure/slope_lines.hpp"
#include "engine/render/particle_dump.hpp"
#include "engine/render/pile_picture.hpp"
#include "sweep/cli/output_guard.hpp"
#include "sweep/cli/output_path.hpp"

namespace sandpile::cli {

namespace {

// pile.png → pile_d000100.png
std::string numbered(const std::string& path, std::int64_t drop) {
  const auto dot = path.rfind('.');
  return fmt::format("{}_d{:06}{}", path.substr(0, dot), drop,
                     dot == std::string::npos ? "" : path.substr(dot));
}

// write_pile_picture's formats, known before the simulation rather than after it.
bool is_picture_name(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".svg";
}

// A file written through a writer that takes a path, renamed over `path` once complete.
template <typename Write>
void write_replacing(const std::string& path, Write write) {
  OutputFile out(path, OutputFile::Kind::by_path);
  if (auto err = write(out.write_path()))
    throw std::runtime_error(with_target_name(err->message, out));
  out.commit();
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
  if (!o.snapshot.empty() && !is_picture_name(o.snapshot))
    throw CLI::ValidationError(
        "--snapshot",
        fmt::format("'{}': a picture is .png or .svg, chosen by the file name", o.snapshot));
  const std::vector<std::string> inputs{o.scene};
  refuse_output_over_inputs(o.output, "--output", inputs, o.force);
  refuse_output_over_inputs(o.trajectory, "--trajectory", inputs, o.force);
  refuse_output_over_inputs(o.snapshot, "--snapshot", inputs, o.force);
  refuse_output_over_inputs(o.dump, "--dump", inputs, o.force);
  if (!o.vtk.empty()) refuse_output_over_inputs(o.vtk + ".pvd", "--vtk", inputs, o.force);
  for (const std::string* path : {&o.output, &o.trajectory, &o.snapshot, &o.vtk, &o.dump})
    make_parent_folders(*path);
}

SnapshotWriter::SnapshotWriter(const SimulateOptions& o) : o_(o) {}
SnapshotWriter::~SnapshotWriter() = default;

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
    write_replacing(file, [&](const std::filesystem::path& at) {
      return render::write_pile_picture(snap, at, opts);
    });
  }
  if (!o_.vtk.empty()) {
    const auto file = fmt::format("{}_d{:06}.vtp", o_.vtk, snap.drop);
    write_replacing(file,
                    [&](const std::filesystem::path& at) { return render::write_vtp(snap, at); });
    if (series_.empty() || series_.back().file != file)
      series_.push_back({static_cast<double>(snap.drop), file});
    write_replacing(o_.vtk + ".pvd", [&](const std::filesystem::path& at) {
      return render::write_pvd(series_, at);
    });
  }
  if (!o_.dump.empty()) {
    if (!dump_) dump_ = std::make_unique<OutputFile>(o_.dump, OutputFile::Kind::by_path);
    if (auto err = render::write_dump_frame(snap, dump_->write_path(), dump_frames_ > 0))
      throw std::runtime_error(with_target_name(err->message, *dump_));
    ++dump_frames_;
    if (final_state) dump_->commit();
  }
}

}  // namespace sandpile::cli
