#include "sweep/cli/unexpected_arguments.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

namespace sandpile::cli {

bool report_unexpected_arguments(const CLI::App& app) {
  const std::vector<std::string> extra = app.remaining(true);
  if (extra.empty()) return false;
  const std::vector<CLI::App*> chosen = app.get_subcommands();  // those given
  if (chosen.empty() && !extra.front().starts_with('-')) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      names.push_back(sub->get_name());
    fmt::print(stderr, "sandpile: unknown subcommand '{}'; the subcommands are: {}\n",
               extra.front(), fmt::join(names, ", "));
    return true;
  }
  // The innermost subcommand given, for the hint.
  std::string path = "sandpile";
  for (const CLI::App* at = chosen.empty() ? nullptr : chosen.front(); at != nullptr;) {
    path += " " + at->get_name();
    const std::vector<CLI::App*> inner = at->get_subcommands();
    at = inner.empty() ? nullptr : inner.front();
  }
  fmt::print(stderr, "{}: unknown option or unexpected argument{} {}; see {} --help\n", path,
             extra.size() > 1 ? "s" : "", fmt::join(extra, " "), path);
  return true;
}

}  // namespace sandpile::cli
