// sandpile: one executable, subcommands registered by each part of the toolkit.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "analysis/reproduce/reproduce_command.hpp"
#include "engine/render/font_caches.hpp"
#include "sweep/cli/commands.hpp"
#ifdef SANDPILE_HAVE_ANALYSIS_DB
#include "analysis/db/register_db_analyses.hpp"
#elif defined(SANDPILE_HAVE_ANALYSIS)
#include "analysis/cli/analyze_command.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "sandpile: molecular-dynamics sandpiles of composite and round grains (Buchholtz & Pöschel "
      "1994)"};
  app.set_version_flag("--version", SANDPILE_VERSION);
  app.require_subcommand(1);
  sandpile::cli::register_simulate_command(app);
  sandpile::cli::register_bench_command(app);
  sandpile::cli::register_check_command(app);
  sandpile::cli::register_run_command(app);
  sandpile::cli::register_store_commands(app);
  sandpile::cli::register_submit_command(app);
  sandpile::reproduce::register_reproduce_command(app);
#ifdef SANDPILE_HAVE_ANALYSIS_DB
  sandpile::analysis::db::register_analyze_with_database(app);
#elif defined(SANDPILE_HAVE_ANALYSIS)
  sandpile::analysis::register_analyze_command(app);
#endif
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    status = app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sandpile: {}\n", e.what());
    status = 1;
  }
  // cairo's text leaves fontconfig caches behind; release them so leak checkers stay quiet.
  sandpile::render::release_font_caches();
  return status;
}
