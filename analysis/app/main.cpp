// sandpile: one executable. The composition root: it registers the commands of the sweep and of
// the analysis, from the top of the tree (the analysis builds on the sweep); nothing includes it.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "analysis/reproduce/reproduce_command.hpp"
#include "engine/render/font_caches.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/cli/exit_codes.hpp"
#include "sweep/cli/finish_command.hpp"
#include "sweep/cli/unexpected_arguments.hpp"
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
  app.footer(sandpile::cli::exit_code::help_text);
  // Every option's default in --help; subcommands inherit this from the app.
  app.option_defaults()->always_capture_default();
  sandpile::cli::register_simulate_command(app);
  sandpile::cli::register_bench_command(app);
  sandpile::cli::register_check_command(app);
  sandpile::cli::register_run_command(app);
  sandpile::cli::register_store_commands(app);
  sandpile::cli::register_forget_command(app);
  sandpile::cli::register_submit_command(app);
  sandpile::reproduce::register_reproduce_command(app);
#ifdef SANDPILE_HAVE_ANALYSIS_DB
  sandpile::analysis::db::register_analyze_with_database(app);
#elif defined(SANDPILE_HAVE_ANALYSIS)
  sandpile::analysis::register_analyze_command(app);
#endif
  namespace exit_code = sandpile::cli::exit_code;
  int status = exit_code::ok;
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    status = e.get_exit_code();  // a command's own status; it has said why
  } catch (const CLI::RequiredError& e) {
    status = sandpile::cli::report_unexpected_arguments(app) ? exit_code::usage
             : app.exit(e) != 0                              ? exit_code::usage
                                                             : exit_code::ok;
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (105-109) mean nothing to shells and workflow engines; 2 is the
    // usage error of POSIX tools.
    status = app.exit(e) != 0 ? exit_code::usage : exit_code::ok;
  } catch (const std::exception& e) {
    fmt::print(stderr, "sandpile: {}\n", e.what());
    status = exit_code::error;
  }
  // cairo's text leaves fontconfig caches behind; release them so leak checkers stay quiet.
  sandpile::render::release_font_caches();
  return sandpile::cli::finish_command(status);
}
