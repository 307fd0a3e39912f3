// The database-backed analyses hang below the same `analyze` as the file-based ones, so a user
// sees one list; the store-backed reader is handed to `avalanches` through AnalyzeIo.
#include "analysis/db/register_db_analyses.hpp"

#include "analysis/db/db_subcommands.hpp"

namespace sandpile::analysis::db {

void register_analyze_with_database(CLI::App& app, AnalyzeIo io) {
  io.database = avalanche_database();
  register_analyze_command(app, io);
  CLI::App* analyze = app.get_subcommand("analyze");
  register_slope_command(*analyze, io);
  register_shape_command(*analyze, io);
  register_mass_command(*analyze, io);
  register_accuracy_command(*analyze, io);
  register_sleeping_command(*analyze, io);
  register_overlaps_command(*analyze, io);
}

}  // namespace sandpile::analysis::db
