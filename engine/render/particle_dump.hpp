// Particle dumps besides VTK, for OVITO, LAMMPS tools, ASE-style readers and awk: a LAMMPS-style
// text dump and extended XYZ. Several frames go into one file one after the other, which both
// formats allow and OVITO plays as an animation. SI units throughout (m, m/s, rad/s, s).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/render/render_error.hpp"
#include "engine/state/pile_snapshot.hpp"

namespace sandpile::render {

enum class DumpFormat {
  lammps,  // ITEM: TIMESTEP (the drop) … ITEM: ATOMS id type mol x y z vx vy vz radius omegaz
  extxyz,  // count line, then Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:grain:I:1:…
};

// By the file name: .dump and .lammpstrj are LAMMPS dumps, .xyz and .extxyz extended XYZ.
std::optional<DumpFormat> dump_format_of(const std::filesystem::path& file);

// One frame: moving disks first (LAMMPS type 1, species "grain", molecule = grain index + 1),
// then the platform (type 2, species "platform", molecule 0, velocity 0). The LAMMPS box holds
// every disk whole; z spans the largest radius each way, so that OVITO draws a 2D slab.
std::string dump_frame(const PileSnapshot& snapshot, DumpFormat format);

// Writes (append = false) or adds (append = true) one frame to file, after the same checks the
// VTK writer makes; the format comes from the file name and an unknown one is an error.
[[nodiscard]] std::optional<RenderError> write_dump_frame(const PileSnapshot& snapshot,
                                                          const std::filesystem::path& file,
                                                          bool append);

}  // namespace sandpile::render
