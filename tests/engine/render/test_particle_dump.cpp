// LAMMPS text dumps and extended XYZ: what OVITO and LAMMPS' own tools read. Each frame is
// parsed back here the way those readers do (ITEM headers, a Properties line) and must give the
// snapshot's disks, values and count, with frames appended one after the other.
#include "engine/render/particle_dump.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "engine/render/text_file.hpp"
#include "scratch_file.hpp"
#include "synthetic_pile.hpp"

namespace sandpile::render {
namespace {

using testing::synthetic_pile;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> values;
  std::istringstream in(line);
  for (double x; in >> x;) values.push_back(x);
  return values;
}

std::string read(const std::filesystem::path& file) {
  auto text = read_text_file(file);
  EXPECT_TRUE(std::holds_alternative<std::string>(text));
  return std::holds_alternative<std::string>(text) ? std::get<std::string>(text) : "";
}

TEST(ParticleDump, FormatComesFromTheFileName) {
  EXPECT_EQ(dump_format_of("a/pile.dump"), DumpFormat::lammps);
  EXPECT_EQ(dump_format_of("pile.lammpstrj"), DumpFormat::lammps);
  EXPECT_EQ(dump_format_of("pile.xyz"), DumpFormat::extxyz);
  EXPECT_EQ(dump_format_of("pile.extxyz"), DumpFormat::extxyz);
  EXPECT_FALSE(dump_format_of("pile.png"));
  const auto error = write_dump_frame(synthetic_pile(), testing::scratch_file("pile.txt"), false);
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("pile.txt"), std::string::npos) << error->message;
  EXPECT_NE(error->message.find(".xyz"), std::string::npos) << error->message;
}

TEST(ParticleDump, LammpsFrameHoldsEveryDiskInsideItsBox) {
  const PileSnapshot s = synthetic_pile();
  const auto lines = lines_of(dump_frame(s, DumpFormat::lammps));
  const std::size_t n = s.x_m.size() + s.platform_x_m.size();
  ASSERT_EQ(lines.size(), 9 + n);
  EXPECT_EQ(lines[0], "ITEM: TIMESTEP");
  EXPECT_EQ(lines[1], std::to_string(s.drop));
  EXPECT_EQ(lines[2], "ITEM: NUMBER OF ATOMS");
  EXPECT_EQ(lines[3], std::to_string(n));
  EXPECT_EQ(lines[4], "ITEM: BOX BOUNDS ff ff pp");
  EXPECT_EQ(lines[8], "ITEM: ATOMS id type mol x y z vx vy vz radius omegaz");
  const auto bx = numbers_of(lines[5]), by = numbers_of(lines[6]);
  for (std::size_t i = 0; i < n; ++i) {
    const auto atom = numbers_of(lines[9 + i]);
    ASSERT_EQ(atom.size(), 11u) << lines[9 + i];
    EXPECT_EQ(atom[0], static_cast<double>(i + 1));  // ids 1 … n
    const bool platform = i >= s.x_m.size();
    EXPECT_EQ(atom[1], platform ? 2 : 1);
    const double r = atom[9];
    EXPECT_GE(atom[3] - r, bx[0]);
    EXPECT_LE(atom[3] + r, bx[1]);
    EXPECT_GE(atom[4] - r, by[0]);
    EXPECT_LE(atom[4] + r, by[1]);
    if (!platform) {
      EXPECT_EQ(atom[2], s.grain[i] + 1);  // molecule ids start at 1; 0 is the platform
      EXPECT_EQ(atom[3], s.x_m[i]);        // shortest round-trip text reads back exactly
      EXPECT_EQ(atom[7], s.vy_m_s[i]);
    } else {
      EXPECT_EQ(atom[2], 0);
      EXPECT_EQ(atom[3], s.platform_x_m[i - s.x_m.size()]);
    }
  }
}

TEST(ParticleDump, ExtendedXyzFrameDeclaresItsColumns) {
  PileSnapshot s = synthetic_pile();
  s.omega_rad_s.assign(s.x_m.size(), 0.0);
  s.omega_rad_s[testing::falling_disk] = 12.5;
  const auto lines = lines_of(dump_frame(s, DumpFormat::extxyz));
  const std::size_t n = s.x_m.size() + s.platform_x_m.size();
  ASSERT_EQ(lines.size(), 2 + n);
  EXPECT_EQ(lines[0], std::to_string(n));
  EXPECT_EQ(
      lines[1].rfind("Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:grain:I:1:omega:R:3 ", 0),
      0u)
      << lines[1];
  EXPECT_NE(lines[1].find("Time=3.25"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("drop=16"), std::string::npos) << lines[1];
  // species, x y z, vx vy vz, radius, grain, ωx ωy ωz: 12 columns.
  const auto& falling = lines[2 + testing::falling_disk];
  EXPECT_EQ(falling.rfind("grain ", 0), 0u);
  const auto values = numbers_of(falling.substr(6));
  ASSERT_EQ(values.size(), 11u) << falling;
  EXPECT_EQ(values[4], -testing::falling_speed_m_s);
  EXPECT_EQ(values[6], testing::disk_radius_m);
  EXPECT_EQ(values[10], 12.5);
  EXPECT_EQ(lines.back().rfind("platform ", 0), 0u);
}

TEST(ParticleDump, FramesFollowOneAnotherInOneFile) {
  const auto file = testing::scratch_file("series.dump");
  PileSnapshot s = synthetic_pile();
  ASSERT_FALSE(write_dump_frame(s, file, false));
  s.drop = 17;
  ASSERT_FALSE(write_dump_frame(s, file, true));
  const std::string text = read(file);
  EXPECT_EQ(text,
            dump_frame(synthetic_pile(), DumpFormat::lammps) + dump_frame(s, DumpFormat::lammps));
  // Writing without append starts the file again.
  ASSERT_FALSE(write_dump_frame(s, file, false));
  EXPECT_EQ(read(file), dump_frame(s, DumpFormat::lammps));
}

TEST(ParticleDump, RefusesABlownUpSnapshot) {
  PileSnapshot s = synthetic_pile();
  s.x_m[0] = std::nan("");
  const auto error = write_dump_frame(s, testing::scratch_file("bad.xyz"), false);
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("bad.xyz"), std::string::npos) << error->message;
}

}  // namespace
}  // namespace sandpile::render
