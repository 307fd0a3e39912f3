#include "sweep/cli/output_path.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace sandpile::cli {

void make_parent_folders(const std::string& path) {
  if (path.empty() || path == "-") return;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create the folder '{}' for '{}': {}",
                                         parent.string(), path, ec.message()));
}

}  // namespace sandpile::cli
