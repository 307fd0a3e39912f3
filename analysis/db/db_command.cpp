// Shared by slope, shape and mass so that they agree on how a database is named, which runs a
// selection means, where plots go and what --json prints.
#include "analysis/db/db_command.hpp"

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"

namespace sandpile::analysis::db {

void add_selection_options(CLI::App& sub, DatabaseOptions& o) {
  sub.add_option("database", o.database, "Result database (sandpile run --db FILE)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* study = sub.add_option("--study", o.study, "Only the done runs of this study");
  sub.add_option("--run", o.runs, "Only these runs (id or unique prefix; repeatable)")
      ->excludes(study);
  sub.add_flag("--json", o.json, "Print the results as JSON");
}

void add_database_options(CLI::App& sub, DatabaseOptions& o) {
  add_selection_options(sub, o);
  sub.add_option("--plot", o.plot_prefix,
                 "Prefix of the PNG/SVG plots (default: next to the database)");
  sub.add_flag("--no-plot", o.no_plot, "Write no plots");
}

std::vector<std::string> Selection::run_ids() const {
  std::vector<std::string> ids;
  for (const auto& r : runs) ids.push_back(r.id);
  return ids;
}

Selection open_selection(const DatabaseOptions& o, const AnalyzeIo& io, std::string_view command) {
  auto reader = ResultsReader::open(o.database);
  if (!reader) cli::fail(io, command, reader.error());
  auto runs = reader->select_runs({o.study, o.runs});
  if (!runs) cli::fail(io, command, runs.error());
  return {std::move(*reader), std::move(*runs)};
}

std::filesystem::path plot_prefix(const DatabaseOptions& o, std::string_view suffix) {
  if (!o.plot_prefix.empty()) return fmt::format("{}-{}", o.plot_prefix, suffix);
  const std::filesystem::path db(o.database);
  return db.parent_path() / fmt::format("{}-{}", db.stem().string(), suffix);
}

void write_plot_or_fail(const PlotSpec& spec, const std::filesystem::path& prefix,
                        const AnalyzeIo& io, std::string_view command, bool quiet) {
  auto files = write_plot(spec, prefix);
  if (!files) cli::fail(io, command, files.error());
  if (!quiet) fmt::print(io.out, "plot: {} and {}\n", files->png.string(), files->svg.string());
}

void store_and_report(const DatabaseOptions& o, const AnalyzeIo& io,
                      const AnalysisIdentity& identity, const store::Json& result) {
  auto saved = save_analysis_result(o.database, identity, store::dump_json(result));
  if (!saved) cli::fail(io, identity.analysis, saved.error());
  const std::string key = analysis_key(identity);
  if (o.json) {
    store::Json report = {{"database", o.database},
                          {"key", key},
                          {"options", store::Json::parse(identity.options_json)}};
    for (const auto& [name, value] : result.items()) report[name] = value;
    fmt::print(io.out, "{}\n", store::dump_json(report));
  } else {
    fmt::print(io.out, "analyses row {} ({})\n", key.substr(0, 16),
               *saved == SaveOutcome::stored      ? "stored"
               : *saved == SaveOutcome::unchanged ? "unchanged, already stored"
                                                  : "not stored: the store is read-only here");
  }
}

}  // namespace sandpile::analysis::db
