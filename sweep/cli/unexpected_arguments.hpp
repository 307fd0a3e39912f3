// CLI11 checks required options and subcommands before it complains about arguments it did not
// recognise, so `sandpile frobnicate` said "A subcommand is required" and `run s.toml --dbb x`
// said "--db is required". This names the unrecognised argument instead.
#pragma once

#include <CLI/CLI.hpp>

namespace sandpile::cli {

// After a RequiredError: when parsing left arguments unmatched, prints them (as an unknown
// subcommand, or as unknown options of the subcommand given) and returns true.
bool report_unexpected_arguments(const CLI::App& app);

}  // namespace sandpile::cli
