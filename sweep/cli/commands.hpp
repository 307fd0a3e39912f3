// Each area of the command line registers its own subcommands on the one CLI11 app; main
// stays a list of these calls.
#pragma once

#include <CLI/CLI.hpp>

namespace sandpile::cli {

void register_simulate_command(CLI::App& app);
void register_bench_command(CLI::App& app);
void register_check_command(CLI::App& app);
void register_run_command(CLI::App& app);
void register_store_commands(CLI::App& app);  // status, query, export, merge, snapshot
void register_forget_command(CLI::App& app);
void register_submit_command(CLI::App& app);  // Slurm job arrays

}  // namespace sandpile::cli
