// Read-only access to a result store for the analyses: which done runs a selection names, how
// they group into parameter sets (params_json without the seed), and their per-drop columns.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "analysis/result.hpp"
#include "sweep/store/sqlite_db.hpp"

namespace sandpile::analysis::db {

struct RunRow {
  std::string id;
  std::string group_json;  // params_json with "seed" removed: runs of one parameter set share it
  std::int64_t seed = 0;
  std::string model;  // "composite" or "disk" (round grains)
  double l_over_r = 0;
  std::int64_t grains = 0;
  double spread = 0;
  std::optional<double> platform_length_m;  // none: unbounded platform
  bool sleeping = false;                    // "sleeping" is among its scene.effects
  // group_json without the sleeping effect and the [sleep] thresholds, then the other effects:
  // what a pile grown without sleeping must share with this one to be its reference.
  std::string without_sleeping;
};

// Empty study and empty run_ids: every done run in the file. Run ids may be given by a unique
// prefix, as printed in the tables.
struct RunSelection {
  std::string study;
  std::vector<std::string> run_ids;
};

class ResultsReader {
 public:
  // Opens an existing store read-only; nothing this class does can write the file.
  static Result<ResultsReader> open(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }

  // Done runs only, in study order (or by id); an error names a run that is missing, ambiguous
  // or not done, and a selection that matches no done run.
  Result<std::vector<RunRow>> select_runs(const RunSelection& selection);

  // One value per drop, in drop order. column must be a column of sandpile::drop_columns; NULL
  // reads as NaN.
  Result<std::vector<double>> real_column(std::string_view run_id, std::string_view column);
  // For the integer columns (avalanche_size, grains_in_heap, …); NULL is an error.
  Result<std::vector<std::int64_t>> integer_column(std::string_view run_id,
                                                   std::string_view column);

 private:
  ResultsReader(std::filesystem::path path, store::SqliteDb db)
      : path_(std::move(path)), db_(std::move(db)) {}
  Result<RunRow> find_run(std::string_view id_or_prefix);

  std::filesystem::path path_;
  store::SqliteDb db_;
};

// Groups of runs with the same group_json, in order of first appearance.
std::vector<std::vector<RunRow>> group_by_parameters(const std::vector<RunRow>& runs);

}  // namespace sandpile::analysis::db
