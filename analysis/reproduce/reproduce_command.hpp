// `sandpile reproduce [--quick | --ci]`: runs the paper's studies through the scheduler, runs the
// analyses on the result database and writes REPORT.md with its figures (issue #7).
#pragma once

#include <CLI/CLI.hpp>

namespace sandpile::reproduce {

void register_reproduce_command(CLI::App& app);

}  // namespace sandpile::reproduce
