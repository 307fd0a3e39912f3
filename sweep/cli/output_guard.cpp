#include "sweep/cli/output_guard.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace sandpile::cli {

namespace {

bool starts_with_sqlite_header(const std::filesystem::path& path) {
  static constexpr char header[] = "SQLite format 3";  // and its NUL: 16 bytes
  std::ifstream in(path, std::ios::binary);
  std::array<char, sizeof header> bytes{};
  return in.read(bytes.data(), bytes.size()) &&
         std::memcmp(bytes.data(), header, sizeof header) == 0;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  const bool same = std::filesystem::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace

bool is_sqlite_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  if (starts_with_sqlite_header(path)) return true;
  const std::string text = path.string();
  for (const std::string_view side : {"-wal", "-shm", "-journal"}) {
    if (text.ends_with(side) &&
        starts_with_sqlite_header(text.substr(0, text.size() - side.size())))
      return true;
  }
  return false;
}

void refuse_output_over_inputs(const std::string& output, std::string_view option,
                               const std::vector<std::string>& inputs, bool force) {
  if (force || output.empty() || output == "-") return;
  for (const std::string& input : inputs) {
    if (same_file(output, input))
      throw std::runtime_error(fmt::format(
          "{} '{}' is {}, which this command reads; an output never replaces an input (--force "
          "to write it anyway); nothing was written",
          option, output, input == output ? "that input" : fmt::format("the input '{}'", input)));
  }
  if (is_sqlite_file(output))
    throw std::runtime_error(fmt::format(
        "{} '{}' is an SQLite database (a result store, or a side file of one), which an output "
        "never replaces (--force to write it anyway); nothing was written",
        option, output));
}

}  // namespace sandpile::cli
