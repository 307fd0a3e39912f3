// The registrars of the database-backed analyses, internal to analysis/db; the public entry is
// register_db_analyses.hpp.
#pragma once

#include "analysis/cli/analyze_command.hpp"

namespace sandpile::analysis::db {

void register_slope_command(CLI::App& analyze, AnalyzeIo io);
void register_shape_command(CLI::App& analyze, AnalyzeIo io);
void register_mass_command(CLI::App& analyze, AnalyzeIo io);
void register_accuracy_command(CLI::App& analyze, AnalyzeIo io);
void register_sleeping_command(CLI::App& analyze, AnalyzeIo io);
void register_overlaps_command(CLI::App& analyze, AnalyzeIo io);

// The store-backed source of `analyze avalanches RESULTS.sqlite`.
AnalysisDatabase avalanche_database();

}  // namespace sandpile::analysis::db
