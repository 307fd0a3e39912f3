// How an analysis leaves its numbers in the database: one row of `analyses` per (analysis,
// options, runs), written only when it is new or changed, so re-running changes nothing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/result.hpp"

namespace sandpile::analysis::db {

struct AnalysisIdentity {
  std::string analysis;      // "slope", "shape", "mass", "avalanches"
  std::string options_json;  // the options that change the numbers (not --json, --plot, threads)
  std::vector<std::string> run_ids;
};

// 64 hex digits: SHA-256 of the analysis name, options and run ids, NUL-separated.
std::string analysis_key(const AnalysisIdentity& identity);

// read_only: the store cannot be written here (a read-only file or directory); nothing cached.
enum class SaveOutcome { stored, unchanged, read_only };

// Opens the database read-write for this insert only (store::ResultStore::save_analysis), and
// not at all when an identical row is already there.
Result<SaveOutcome> save_analysis_result(const std::filesystem::path& database,
                                         const AnalysisIdentity& identity,
                                         const std::string& result_json);

// The caption line of a plot: "data: results.sqlite, 6 runs (3f2a9c1b, 9b1c0d2e, … )".
std::string describe_source(const std::filesystem::path& database,
                            const std::vector<std::string>& run_ids);

}  // namespace sandpile::analysis::db
