// The database source of `analyze avalanches`: the per-drop avalanche measure of each selected
// run as positive integers. Sizes are counts already; the mass lost is counted in grain masses
// (the run's heap_mass_kg/grains_in_heap) and the slope change in bins of 0.1° unless --bin says
// otherwise, rounded to the nearest integer, so that 0 still means "nothing happened".
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/db/analysis_record.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/db/results_reader.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {
namespace {

constexpr double default_slope_bin_deg = 0.1;

// Mean mass of a grain in the run: the heap mass over its grains at the last drop with any.
Result<double> grain_mass_kg(ResultsReader& reader, const std::string& run_id) {
  auto mass = reader.real_column(run_id, "heap_mass_kg");
  if (!mass) return mass.error();
  auto grains = reader.integer_column(run_id, "grains_in_heap");
  if (!grains) return grains.error();
  for (std::size_t i = grains->size(); i-- > 0;)
    if ((*grains)[i] > 0 && std::isfinite((*mass)[i]) && (*mass)[i] > 0)
      return (*mass)[i] / static_cast<double>((*grains)[i]);
  return AnalysisError{
      fmt::format("run {}: no drop with grains on the platform, so no grain mass "
                  "to count mass in; give --bin KG",
                  run_id)};
}

std::vector<std::int64_t> in_units(const std::vector<double>& values, double unit) {
  std::vector<std::int64_t> out;
  out.reserve(values.size());
  for (double v : values) out.push_back(std::isfinite(v) ? std::llround(std::fabs(v) / unit) : 0);
  return out;
}

Result<DatabaseSample> load(const DatabaseSampleQuery& q) {
  if (q.measure != "size" && q.measure != "mass" && q.measure != "slope")
    return AnalysisError{fmt::format("--measure {}: expected size, mass or slope", q.measure)};
  auto reader = ResultsReader::open(q.database);
  if (!reader) return reader.error();
  auto runs = reader->select_runs({q.study, q.runs});
  if (!runs) return runs.error();
  DatabaseSample sample;
  for (const RunRow& run : *runs) {
    sample.run_ids.push_back(run.id);
    if (q.measure == "size") {
      auto sizes = reader->integer_column(run.id, "avalanche_size");
      if (!sizes) return sizes.error();
      sample.per_run.push_back(std::move(*sizes));
      continue;
    }
    const bool mass = q.measure == "mass";
    auto values = reader->real_column(run.id, mass ? "mass_lost_kg" : "d_slope_deg");
    if (!values) return values.error();
    double unit = q.bin > 0 ? q.bin : default_slope_bin_deg;
    if (mass && q.bin <= 0) {
      auto m = grain_mass_kg(*reader, run.id);
      if (!m) return m.error();
      unit = *m;
    }
    sample.per_run.push_back(in_units(*values, unit));
  }
  if (q.measure == "size")
    sample.quantity = "avalanche size N_A";
  else if (q.measure == "mass")
    sample.quantity =
        q.bin > 0 ? fmt::format("mass lost (units of {:g} kg)", q.bin) : "mass lost (grain masses)";
  else
    sample.quantity = fmt::format("|slope change| (units of {:g} deg)",
                                  q.bin > 0 ? q.bin : default_slope_bin_deg);
  sample.source = describe_source(q.database, sample.run_ids);
  const store::Json options = {{"bin", q.bin > 0 ? store::Json(q.bin) : store::Json(nullptr)},
                               {"measure", q.measure}};
  sample.options_json = store::dump_json(options);
  return sample;
}

Status save(const std::string& database, const std::string& analysis,
            const std::string& options_json, const std::vector<std::string>& run_ids,
            const std::string& result_json) {
  auto saved = save_analysis_result(database, {analysis, options_json, run_ids}, result_json);
  if (!saved) return saved.error();
  return {};
}

}  // namespace

AnalysisDatabase avalanche_database() {
  return {&load, &save};
}

}  // namespace sandpile::analysis::db
