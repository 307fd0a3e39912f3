#include "sweep/cli/lammps_peer.hpp"

#include <fmt/format.h>

#include <stdlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sandpile::cli {

namespace {

struct PrivateFolder {
  std::string path;
  ~PrivateFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

LammpsRates run_lammps_peer(const std::string& script, std::int64_t disks, std::int64_t steps,
                            std::int64_t steps2) {
  namespace fs = std::filesystem;
  if (!fs::exists(script))
    throw std::runtime_error(fmt::format("LAMMPS runner '{}' not found", script));
  // A folder of this benchmark's own (mkdtemp): two benchmarks at once once wrote and read one
  // fixed file name.
  std::string folder = (fs::temp_directory_path() / "sandpile_lammps_XXXXXX").string();
  if (::mkdtemp(folder.data()) == nullptr)
    throw std::runtime_error(
        fmt::format("cannot make a temporary folder {}: {}", folder, std::strerror(errno)));
  const PrivateFolder cleanup{folder};
  const auto out = fs::path(folder) / fmt::format("rates_{}.txt", disks);
  // The runner needs K2 > 0 to time the settled bed; 1 step is effectively none.
  const auto cmd = fmt::format("OUT_FILE='{}' K={} K2={} bash '{}' {} > /dev/null 2>&1",
                               out.string(), steps, steps2 > 0 ? steps2 : 1, script, disks);
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(
        fmt::format("LAMMPS runner failed (is the Debian package lammps installed?): {}", cmd));
  std::ifstream in(out);
  std::string line;
  LammpsRates r;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::int64_t n, st;
    std::string run;
    double loop, rate;
    if (ss >> n >> run >> st >> loop >> rate) {
      if (run == "run1") r.run1 = rate;
      if (run == "run2") r.run2 = rate;
    }
  }
  if (r.run1 <= 0)
    throw std::runtime_error(fmt::format("could not read LAMMPS rates from {}", out.string()));
  return r;
}

}  // namespace sandpile::cli
