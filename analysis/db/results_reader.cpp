// The SQL of the analyses lives here, so the analyses themselves see runs and series only. The
// seed is removed from params_json with SQLite's json_remove (json1, built into Debian's SQLite).
#include "analysis/db/results_reader.hpp"

#include <algorithm>
#include <variant>

#include <fmt/format.h>

#include "engine/measure/drop_record.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"
#include "sweep/store/store_error.hpp"

namespace sandpile::analysis::db {
namespace {

// A study's runs carry the seed as scene.seed; hand-made stores may put it at the top level.
constexpr std::string_view run_columns =
    "r.id, json_remove(r.params_json, '$.scene.seed', '$.seed'), r.seed, r.model, r.l_over_r, "
    "r.grains, r.spread, r.platform_length_m, r.status, "
    "EXISTS (SELECT 1 FROM json_each(r.params_json, '$.scene.effects') e "
    "WHERE e.value = 'sleeping'), "
    "json_remove(r.params_json, '$.scene.seed', '$.seed', '$.scene.effects', '$.sleep') || "
    "(SELECT json_group_array(e.value) FROM json_each(r.params_json, '$.scene.effects') e "
    "WHERE e.value != 'sleeping')";

RunRow read_run(const store::Statement& s) {
  RunRow row;
  row.id = s.column_text(0);
  row.group_json = s.column_text(1);
  row.seed = s.column_int(2);
  row.model = s.column_text(3);
  row.l_over_r = s.column_double(4);
  row.grains = s.column_int(5);
  row.spread = s.column_double(6);
  if (!s.column_is_null(7)) row.platform_length_m = s.column_double(7);
  row.sleeping = s.column_int(9) != 0;
  row.without_sleeping = s.column_text(10);
  return row;
}

// The column's entry in drop_columns, or nothing: names are checked before they enter SQL.
const DropColumn* find_column(std::string_view name) {
  for (const DropColumn& c : drop_columns)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

Result<ResultsReader> ResultsReader::open(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return AnalysisError{fmt::format("{}: no such result database", path.string())};
  try {
    return ResultsReader(path, store::open_store_read_only(path));
  } catch (const store::StoreError& e) {
    return AnalysisError{e.what()};
  }
}

Result<RunRow> ResultsReader::find_run(std::string_view id_or_prefix) {
  store::Statement s = db_.prepare(
      fmt::format("SELECT {} FROM runs r WHERE r.id = ?1 OR substr(r.id, 1, length(?1)) = ?1 "
                  "ORDER BY r.id = ?1 DESC, r.id LIMIT 2",
                  run_columns));
  s.bind_all(id_or_prefix);
  if (!s.step()) return AnalysisError{fmt::format("{}: no run {}", path_.string(), id_or_prefix)};
  RunRow row = read_run(s);
  const std::string status = s.column_text(8);
  const bool exact = row.id == id_or_prefix;
  if (!exact && s.step())
    return AnalysisError{fmt::format("{}: run prefix {} is ambiguous ({}, {}, …)", path_.string(),
                                     id_or_prefix, row.id, s.column_text(0))};
  if (status != "done")
    return AnalysisError{fmt::format("{}: run {} is {}, not done", path_.string(), row.id, status)};
  return row;
}

Result<std::vector<RunRow>> ResultsReader::select_runs(const RunSelection& selection) {
  try {
    std::vector<RunRow> rows;
    if (!selection.run_ids.empty()) {
      for (const auto& id : selection.run_ids) {
        auto row = find_run(id);
        if (!row) return row.error();
        if (std::none_of(rows.begin(), rows.end(),
                         [&](const RunRow& r) { return r.id == row->id; }))
          rows.push_back(std::move(*row));
      }
      return rows;
    }
    const bool by_study = !selection.study.empty();
    store::Statement s = db_.prepare(
        by_study
            ? fmt::format("SELECT {} FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
                          "WHERE sr.study = ?1 AND r.status = 'done' ORDER BY sr.position, r.id",
                          run_columns)
            : fmt::format("SELECT {} FROM runs r WHERE r.status = 'done' ORDER BY r.id",
                          run_columns));
    if (by_study) s.bind_all(selection.study);
    while (s.step()) rows.push_back(read_run(s));
    if (rows.empty())
      return AnalysisError{
          by_study ? fmt::format("{}: study '{}' has no done runs", path_.string(), selection.study)
                   : fmt::format("{}: no done runs", path_.string())};
    return rows;
  } catch (const store::StoreError& e) {
    return AnalysisError{e.what()};
  }
}

Result<std::vector<double>> ResultsReader::real_column(std::string_view run_id,
                                                       std::string_view column) {
  if (find_column(column) == nullptr)
    return AnalysisError{
        fmt::format("no drops column '{}' (engine/measure/drop_record.hpp)", column)};
  try {
    store::Statement s = db_.prepare(
        fmt::format("SELECT \"{}\" FROM drops WHERE run_id = ?1 ORDER BY \"drop\"", column));
    s.bind_all(run_id);
    std::vector<double> values;
    while (s.step()) values.push_back(s.column_double(0));
    return values;
  } catch (const store::StoreError& e) {
    return AnalysisError{e.what()};
  }
}

Result<std::vector<std::int64_t>> ResultsReader::integer_column(std::string_view run_id,
                                                                std::string_view column) {
  const DropColumn* c = find_column(column);
  if (c == nullptr || !std::holds_alternative<std::int64_t DropRecord::*>(c->member))
    return AnalysisError{fmt::format("no integer drops column '{}'", column)};
  try {
    store::Statement s = db_.prepare(fmt::format(
        "SELECT \"{}\", \"drop\" FROM drops WHERE run_id = ?1 ORDER BY \"drop\"", column));
    s.bind_all(run_id);
    std::vector<std::int64_t> values;
    while (s.step()) {
      if (s.column_is_null(0))
        return AnalysisError{fmt::format("{}: run {} drop {}: {} is NULL", path_.string(), run_id,
                                         s.column_int(1), column)};
      values.push_back(s.column_int(0));
    }
    return values;
  } catch (const store::StoreError& e) {
    return AnalysisError{e.what()};
  }
}

std::vector<std::vector<RunRow>> group_by_parameters(const std::vector<RunRow>& runs) {
  std::vector<std::vector<RunRow>> groups;
  for (const RunRow& run : runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const std::vector<RunRow>& g) {
      return g.front().group_json == run.group_json;
    });
    if (it == groups.end())
      groups.push_back({run});
    else
      it->push_back(run);
  }
  return groups;
}

}  // namespace sandpile::analysis::db
