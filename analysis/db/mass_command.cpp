// `sandpile analyze mass RESULTS.sqlite`: the mass on the platform against drop events (Fig. 5),
// the slope-change and mass-change series of Fig. 6, and the fraction of avalanches
// (avalanche_size >= --threshold) that the mass signal misses (mass_lost_kg == 0).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/block_average.hpp"
#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/db/mass_series.hpp"
#include "analysis/db/slope_statistics.hpp"
#include "sweep/cli/number_checks.hpp"

namespace sandpile::analysis::db {
namespace {

struct MassOptions {
  DatabaseOptions db;
  std::int64_t threshold = 1;
  double transient = 0.5;
};

struct RunMass {
  RunRow run;
  std::vector<double> drop, heap_mass_kg, mass_lost_kg, d_slope_deg;
  MissedAvalanches missed;
  double mean_kg = no_value, sem_kg = no_value;  // heap mass after the transient
};

Result<RunMass> load_run(ResultsReader& reader, const RunRow& row, const MassOptions& o) {
  RunMass m;
  m.run = row;
  for (auto [column, target] : {std::pair{"drop", &m.drop},
                                {"heap_mass_kg", &m.heap_mass_kg},
                                {"mass_lost_kg", &m.mass_lost_kg},
                                {"d_slope_deg", &m.d_slope_deg}}) {
    auto values = reader.real_column(row.id, column);
    if (!values) return values.error();
    *target = std::move(*values);
  }
  auto sizes = reader.integer_column(row.id, "avalanche_size");
  if (!sizes) return sizes.error();
  m.missed = count_missed_avalanches(*sizes, m.mass_lost_kg, o.threshold);
  std::vector<double> tail;
  const auto first = static_cast<std::size_t>(o.transient * static_cast<double>(m.drop.size()));
  for (std::size_t i = first; i < m.heap_mass_kg.size(); ++i)
    if (std::isfinite(m.heap_mass_kg[i])) tail.push_back(m.heap_mass_kg[i]);
  if (!tail.empty()) {
    double sum = 0;
    for (double v : tail) sum += v;
    m.mean_kg = sum / static_cast<double>(tail.size());
  }
  if (tail.size() >= 32) m.sem_kg = block_average(tail).sem;
  return m;
}

PlotSpec series_plot(const std::vector<RunMass>& runs, std::string title, std::string y_label,
                     std::vector<double> RunMass::*member, const std::string& caption) {
  PlotSpec spec;
  spec.title = std::move(title);
  spec.x_label = "drop event";
  spec.y_label = std::move(y_label);
  spec.caption = caption;
  for (const auto& r : runs) {
    LineSeries line;
    line.title = fmt::format("{} seed {}{}", r.run.id.substr(0, 8), r.run.seed,
                             r.run.platform_length_m
                                 ? fmt::format(", P = {:.0f} mm", 1e3 * *r.run.platform_length_m)
                                 : std::string(", unbounded"));
    const auto& y = r.*member;
    for (std::size_t i = 0; i < r.drop.size(); ++i)
      if (std::isfinite(y[i])) line.x.push_back(r.drop[i]), line.y.push_back(y[i]);
    spec.lines.push_back(std::move(line));
  }
  return spec;
}

void run(const MassOptions& o, const AnalyzeIo& io) {
  Selection selection = open_selection(o.db, io, "mass");
  std::vector<RunMass> runs;
  MissedAvalanches total;
  store::Json runs_json = store::Json::array();
  for (const auto& row : selection.runs) {
    auto m = load_run(selection.reader, row, o);
    if (!m) cli::fail(io, "mass", m.error());
    total.avalanches += m->missed.avalanches, total.missed += m->missed.missed;
    runs_json.push_back(
        {{"id", row.id},
         {"platform_length_m",
          row.platform_length_m ? store::Json(*row.platform_length_m) : store::Json(nullptr)},
         {"drops", m->drop.size()},
         {"final_heap_mass_kg", m->heap_mass_kg.empty() ? no_value : m->heap_mass_kg.back()},
         {"mean_heap_mass_kg", m->mean_kg},
         {"sem_heap_mass_kg", m->sem_kg},
         {"avalanches", m->missed.avalanches},
         {"missed_by_mass", m->missed.missed},
         {"missed_fraction", m->missed.fraction()}});
    runs.push_back(std::move(*m));
  }
  const store::Json result = {{"threshold", o.threshold},
                              {"transient_fraction", o.transient},
                              {"runs", runs_json},
                              {"avalanches", total.avalanches},
                              {"missed_by_mass", total.missed},
                              {"missed_fraction", total.fraction()}};
  const AnalysisIdentity identity{
      "mass", store::dump_json({{"threshold", o.threshold}, {"transient", o.transient}}),
      selection.run_ids()};
  if (!o.db.json) {
    fmt::print(io.out, "Mass on the platform and avalanches (Fig. 5, 6): {}, {} runs\n",
               o.db.database, runs.size());
    fmt::print(io.out, "  {:<12} {:>9} {:>6} {:>12} {:>22} {:>10} {:>7} {:>8}\n", "run", "P [mm]",
               "drops", "final [kg]", "mean after transient", "avalanches", "missed", "fraction");
    for (const auto& r : runs)
      fmt::print(
          io.out, "  {:<12} {:>9} {:>6} {:>12.5g} {:>11.5g} ± {:<8.2g} {:>10} {:>7} {:>8.3f}\n",
          r.run.id.substr(0, 12),
          r.run.platform_length_m ? fmt::format("{:.0f}", 1e3 * *r.run.platform_length_m) : "-",
          r.drop.size(), r.heap_mass_kg.empty() ? no_value : r.heap_mass_kg.back(), r.mean_kg,
          r.sem_kg, r.missed.avalanches, r.missed.missed, r.missed.fraction());
    fmt::print(
        io.out,
        "avalanches (avalanche_size >= {}): {}, missed by the mass signal (mass_lost_kg == 0): "
        "{} ({:.1f} %)\n",
        o.threshold, total.avalanches, total.missed, 100 * total.fraction());
  }
  store_and_report(o.db, io, identity, result);
  if (o.db.no_plot) return;
  const std::string caption = describe_source(o.db.database, identity.run_ids);
  write_plot_or_fail(series_plot(runs, "Mass on the platform (Fig. 5)", "heap mass [kg]",
                                 &RunMass::heap_mass_kg, caption),
                     plot_prefix(o.db, "mass"), io, "mass", o.db.json);
  write_plot_or_fail(series_plot(runs, "Slope change per drop (Fig. 6a)", "ΔΦ [deg]",
                                 &RunMass::d_slope_deg, caption),
                     plot_prefix(o.db, "mass-slope-change"), io, "mass", o.db.json);
  write_plot_or_fail(series_plot(runs, "Mass lost at the edge per drop (Fig. 6b)", "mass lost [kg]",
                                 &RunMass::mass_lost_kg, caption),
                     plot_prefix(o.db, "mass-lost"), io, "mass", o.db.json);
}

}  // namespace

void register_mass_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<MassOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "mass", "Mass on the platform, slope and mass change per drop, avalanches the mass misses");
  add_database_options(*sub, options->db);
  sub->add_option("--threshold", options->threshold,
                  "Smallest avalanche_size that counts as an avalanche")
      ->capture_default_str()
      ->check(sandpile::cli::integer_at_least(1));
  sub->add_option("--transient", options->transient,
                  "Fraction of the drops left out before the mean heap mass")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
