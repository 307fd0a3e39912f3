// What the tests of the database analyses share: a store of finished synthetic runs built with
// store::ResultStore, `sandpile analyze ...` with the database analyses (analyze_cli.hpp), and
// single numbers read back from the store.
#pragma once

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/db/register_db_analyses.hpp"
#include "analyze_cli.hpp"
#include "engine/measure/drop_record.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/store/schema.hpp"

namespace sandpile::analysis::testing {

struct Synthetic {
  sandpile::store::RunSpec spec;
  std::vector<DropRecord> drops;
};

// Registers the runs as one study, in order, and finishes each with its drops (wall time 1 s).
inline std::filesystem::path build_store(const std::filesystem::path& path,
                                         const std::string& study,
                                         const std::vector<Synthetic>& runs) {
  sandpile::store::ResultStore store(path);
  std::vector<sandpile::store::RunSpec> specs;
  for (const auto& r : runs) specs.push_back(r.spec);
  store.register_study(study, "# synthetic", specs);
  while (auto claim = store.claim_next(study, "test", std::chrono::seconds(60))) {
    for (const auto& r : runs)
      if (r.spec.id == claim->run_id)
        store.finish_run({claim->run_id, "test", r.drops, {}, 1.0, "host", "test"});
  }
  return path;
}

// `sandpile analyze args...` with the database analyses.
inline Outcome run(std::vector<std::string> args) {
  return run_analyze(db::register_analyze_with_database, std::move(args));
}

// The one value of a one-row, one-column query.
inline double number(const std::filesystem::path& db, const std::string& sql) {
  sandpile::store::SqliteDb c = sandpile::store::open_store_read_only(db);
  const auto result = sandpile::store::run_query(c, sql);
  EXPECT_EQ(result.rows.size(), 1u) << sql;
  const auto& v = result.rows.at(0).at(0);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  ADD_FAILURE() << sql << " is not a number";
  return std::nan("");
}

// The whole file, to show that an analysis left it alone.
inline std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The query that reads path (a JSON path) from the stored result of the analysis.
inline std::string stored(const std::string& analysis, const std::string& path) {
  return "SELECT json_extract(result_json, '" + path + "') FROM analyses WHERE analysis = '" +
         analysis + "'";
}

}  // namespace sandpile::analysis::testing
