// Text written with fmt's shortest round-trip form, so reading a frame back gives the same
// doubles; the column sets are the ones OVITO maps to its standard particle properties.
#include "engine/render/particle_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <limits>

#include "engine/render/snapshot_check.hpp"
#include "engine/render/text_file.hpp"

namespace sandpile::render {
namespace {

// One disk of either kind, in the order of the dump.
struct Disk {
  double x, y, vx, vy, r, omega;
  int grain;  // -1 on the platform
};

template <class Visit>
void for_each_disk(const PileSnapshot& s, Visit&& visit) {
  for (std::size_t i = 0; i < s.x_m.size(); ++i)
    visit(Disk{s.x_m[i], s.y_m[i], s.vx_m_s[i], s.vy_m_s[i], s.radius_m[i],
               s.omega_rad_s.empty() ? 0.0 : s.omega_rad_s[i], s.grain[i]});
  for (std::size_t i = 0; i < s.platform_x_m.size(); ++i)
    visit(Disk{s.platform_x_m[i], s.platform_y_m[i], 0, 0, s.platform_radius_m[i], 0, -1});
}

void lammps_frame(fmt::memory_buffer& out, const PileSnapshot& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x_lo = inf, x_hi = -inf, y_lo = inf, y_hi = -inf, r_max = 0;
  std::size_t n = 0;
  for_each_disk(s, [&](const Disk& d) {
    x_lo = std::min(x_lo, d.x - d.r), x_hi = std::max(x_hi, d.x + d.r);
    y_lo = std::min(y_lo, d.y - d.r), y_hi = std::max(y_hi, d.y + d.r);
    r_max = std::max(r_max, d.r);
    ++n;
  });
  if (n == 0) x_lo = x_hi = y_lo = y_hi = 0;
  auto it = std::back_inserter(out);
  // 2D as LAMMPS runs it: x and y fixed walls, z periodic and as thick as the largest disk.
  fmt::format_to(it,
                 "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS ff ff pp\n"
                 "{} {}\n{} {}\n{} {}\nITEM: ATOMS id type mol x y z vx vy vz radius omegaz\n",
                 s.drop, n, x_lo, x_hi, y_lo, y_hi, -r_max, r_max);
  std::size_t id = 0;
  for_each_disk(s, [&](const Disk& d) {
    const bool fixed = d.grain < 0;
    fmt::format_to(it, "{} {} {} {} {} 0 {} {} 0 {} {}\n", ++id, fixed ? 2 : 1,
                   fixed ? 0 : d.grain + 1, d.x, d.y, d.vx, d.vy, d.r, d.omega);
  });
}

void extxyz_frame(fmt::memory_buffer& out, const PileSnapshot& s) {
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "{}\nProperties=species:S:1:pos:R:3:velo:R:3:radius:R:1:grain:I:1:omega:R:3 "
                 "Time={} drop={} pbc=\"F F F\" units=\"m m/s rad/s s\"\n",
                 s.x_m.size() + s.platform_x_m.size(), s.time_s, s.drop);
  for_each_disk(s, [&](const Disk& d) {
    fmt::format_to(it, "{} {} {} 0 {} {} 0 {} {} 0 0 {}\n", d.grain < 0 ? "platform" : "grain", d.x,
                   d.y, d.vx, d.vy, d.r, d.grain, d.omega);
  });
}

}  // namespace

std::optional<DumpFormat> dump_format_of(const std::filesystem::path& file) {
  const auto ext = file.extension().string();
  if (ext == ".dump" || ext == ".lammpstrj") return DumpFormat::lammps;
  if (ext == ".xyz" || ext == ".extxyz") return DumpFormat::extxyz;
  return std::nullopt;
}

std::string dump_frame(const PileSnapshot& snapshot, DumpFormat format) {
  fmt::memory_buffer out;
  if (format == DumpFormat::lammps)
    lammps_frame(out, snapshot);
  else
    extxyz_frame(out, snapshot);
  return fmt::to_string(out);
}

std::optional<RenderError> write_dump_frame(const PileSnapshot& snapshot,
                                            const std::filesystem::path& file, bool append) {
  const auto format = dump_format_of(file);
  if (!format)
    return RenderError{
        fmt::format("{}: a particle dump is .dump or .lammpstrj (LAMMPS text) or .xyz or .extxyz "
                    "(extended XYZ), by its name",
                    file.string())};
  if (auto error = check_snapshot(snapshot, file, EmptySnapshot::allowed)) return error;
  const std::string text = dump_frame(snapshot, *format);
  return append ? append_text_file(file, text) : write_text_file(file, text);
}

}  // namespace sandpile::render
