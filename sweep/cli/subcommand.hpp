// The CLI11 set-up the sweep's subcommands share: a subcommand whose options are parsed into one
// Options object (shared with its callback, since CLI11 writes the options after registration),
// and the study file that run, check and submit take.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>

namespace sandpile::cli {

template <class Options>
struct Subcommand {
  CLI::App* cmd;
  std::shared_ptr<Options> options;
};

// Adds the subcommand `name` to app; run(options) is called once the command line is parsed.
template <class Options, class Run>
Subcommand<Options> add_subcommand_with(CLI::App& app, const std::string& name,
                                        const std::string& description, Run run) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->callback([options, run = std::move(run)] { run(*options); });
  return {cmd, options};
}

inline CLI::Option* add_study_argument(CLI::App& cmd, std::string& study) {
  return cmd.add_option("study", study, "Study file (TOML)")->required();
}

}  // namespace sandpile::cli
