// What the database-backed analyses share on the command line: the database argument, the run
// selection, --json and the plot prefix, and the last steps of every one of them (store the
// numbers, print them, write the plot).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/cli/analyze_command.hpp"
#include "analysis/db/analysis_record.hpp"
#include "analysis/db/results_reader.hpp"
#include "analysis/plot.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {

struct DatabaseOptions {
  std::string database;
  std::string study;
  std::vector<std::string> runs;
  bool json = false;
  std::string plot_prefix;  // empty: <database directory>/<database stem>-<analysis>
  bool no_plot = false;
};

// The database, --study, --run and --json; add_database_options adds the plot options too.
void add_selection_options(CLI::App& sub, DatabaseOptions& options);
void add_database_options(CLI::App& sub, DatabaseOptions& options);

struct Selection {
  ResultsReader reader;
  std::vector<RunRow> runs;
  std::vector<std::string> run_ids() const;
};

// Each of these prints the error to io.err and throws CLI::RuntimeError(1) on failure.
Selection open_selection(const DatabaseOptions& options, const AnalyzeIo& io,
                         std::string_view command);
std::filesystem::path plot_prefix(const DatabaseOptions& options, std::string_view suffix);
void write_plot_or_fail(const PlotSpec& spec, const std::filesystem::path& prefix,
                        const AnalyzeIo& io, std::string_view command, bool quiet);

// Saves the result under the identity; with --json prints it (with the database, key and options
// in front), else says whether the row was new.
void store_and_report(const DatabaseOptions& options, const AnalyzeIo& io,
                      const AnalysisIdentity& identity, const store::Json& result);

}  // namespace sandpile::analysis::db
