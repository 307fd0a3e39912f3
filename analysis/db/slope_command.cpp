// `sandpile analyze slope RESULTS.sqlite`: Φ against the number of grains dropped for each run
// (Fig. 3), and per parameter set the mean over seeds after a transient with its errors and the
// trend dΦ/dN with a 95 % interval, for both slope estimators.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/db/slope_ensemble.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {
namespace {

struct SlopeOptions {
  DatabaseOptions db;
  double transient = 0.5;
};

using store::Json;

Json trend_json(const Trend& t) {
  return {{"deg_per_grain", t.slope},
          {"error", t.error},
          {"ci95", {t.ci95.low, t.ci95.high}},
          {"dof", t.dof},
          {"consistent_with_zero", t.consistent_with_zero()}};
}

Json result_json(const SlopeEnsembles& e) {
  Json estimators = Json::object();
  for (SlopeEstimator est : slope_estimators) {
    const auto i = static_cast<std::size_t>(est);
    Json runs = Json::array(), sets = Json::array();
    for (const auto& r : e.runs) {
      const SeriesSlope& s = r.stats[i];
      runs.push_back({{"id", r.run.id},
                      {"set", r.set},
                      {"seed", r.run.seed},
                      {"drops", s.drops},
                      {"first_used", s.first_used},
                      {"used", s.used},
                      {"mean_deg", s.mean},
                      {"sem_deg", s.sem},
                      {"sem_method", s.sem_method},
                      {"trend", trend_json(s.trend)}});
    }
    for (std::size_t k = 0; k < e.sets.size(); ++k) {
      const EnsembleSlope& s = e.sets[k].stats[i];
      const RunRow& first = e.first_run(e.sets[k]);
      sets.push_back({{"set", k},
                      {"params", Json::parse(first.group_json)},
                      {"model", first.model},
                      {"l_over_r", first.l_over_r},
                      {"grains", first.grains},
                      {"runs", s.runs},
                      {"mean_deg", s.mean},
                      {"seed_sd_deg", s.seed_sd},
                      {"seed_sem_deg", s.seed_sem},
                      {"within_sem_deg", s.within_sem},
                      {"trend", trend_json(s.trend)}});
    }
    estimators[column_of(est)] = {{"runs", runs}, {"sets", sets}};
  }
  return {{"transient_fraction", e.transient_fraction}, {"estimators", estimators}};
}

std::string interval(const Trend& t) {
  return fmt::format("{:+.2e} ± {:.2e}  [{:+.2e}, {:+.2e}]", t.slope, t.error, t.ci95.low,
                     t.ci95.high);
}

void print_table(std::FILE* out, const SlopeOptions& o, const SlopeEnsembles& e) {
  fmt::print(out, "Slope Φ against grains dropped (Fig. 3): {}, {} runs in {} parameter sets\n",
             o.db.database, e.runs.size(), e.sets.size());
  fmt::print(out, "transient: the first {:.0f} % of each run's drops are left out (--transient)\n",
             100 * e.transient_fraction);
  for (SlopeEstimator est : slope_estimators) {
    const auto i = static_cast<std::size_t>(est);
    fmt::print(out, "\n{} ({})\n", column_of(est),
               est == SlopeEstimator::eq13 ? "Eq. 11-13" : "straight-line fit of h(x)");
    fmt::print(out, "  {:<12} {:>3} {:>6} {:>6} {:>5}  {:>18}  {}\n", "run", "set", "seed", "drops",
               "used", "Φ ± sem [deg]", "dΦ/dN [deg/grain] ± se [95 %]");
    for (const auto& r : e.runs) {
      const SeriesSlope& s = r.stats[i];
      fmt::print(out, "  {:<12} {:>3} {:>6} {:>6} {:>5}  {:>8.3f} ± {:<7.3f}  {}  ({})\n",
                 r.run.id.substr(0, 12), r.set, r.run.seed, s.drops, s.used, s.mean, s.sem,
                 interval(s.trend), s.sem_method);
    }
    fmt::print(out, "  {:<3} {:<9} {:>6} {:>6} {:>4}  {:>8} {:>8} {:>8}  {}  {}\n", "set", "model",
               "L/r", "grains", "runs", "Φ [deg]", "±seeds", "±within",
               "dΦ/dN over seeds ± se [95 %]", "N-independent");
    for (std::size_t k = 0; k < e.sets.size(); ++k) {
      const EnsembleSlope& s = e.sets[k].stats[i];
      const RunRow& first = e.first_run(e.sets[k]);
      fmt::print(
          out, "  {:<3} {:<9} {:>6.3f} {:>6} {:>4}  {:>8.3f} {:>8.3f} {:>8.3f}  {}  {}\n", k,
          first.model, first.l_over_r, first.grains, s.runs, s.mean, s.seed_sem, s.within_sem,
          interval(s.trend),
          std::isfinite(s.trend.slope) ? (s.trend.consistent_with_zero() ? "yes" : "no") : "-");
    }
  }
}

PlotSpec slope_plot(const SlopeOptions& o, const SlopeEnsembles& e, const std::string& caption) {
  PlotSpec spec;
  spec.title = "Slope against grains dropped (Fig. 3), Eq. 11-13";
  spec.x_label = "grains dropped N";
  spec.y_label = "slope Φ [deg]";
  spec.caption = caption + fmt::format("; bands: set mean ± seed s.e. after the first {:.0f} %",
                                       100 * o.transient);
  // One colour and one key entry per set, shared by all its runs and its mean: with dozens of
  // runs a per-run key would cover the plot, and a colour per run would leave most unnamed.
  const auto set_colour = [](std::size_t set) { return static_cast<int>(set) + 1; };
  for (const auto& r : e.runs) {
    LineSeries line;
    const auto& members = e.sets[r.set].members;
    const bool first = members.front() == static_cast<std::size_t>(&r - e.runs.data());
    line.colour = set_colour(r.set);
    line.title = first ? fmt::format("set {}, L/r = {:g} ({}), {} run{}", r.set, r.run.l_over_r,
                                     r.run.model, members.size(), members.size() == 1 ? "" : "s")
                       : "";
    for (std::size_t d = 0; d < r.drop.size(); ++d)
      if (std::isfinite(r.phi_deg[0][d]))
        line.x.push_back(r.drop[d]), line.y.push_back(r.phi_deg[0][d]);
    spec.lines.push_back(std::move(line));
  }
  for (std::size_t k = 0; k < e.sets.size(); ++k) {
    const EnsembleSlope& s = e.sets[k].stats[0];
    const RunSlopes& first = e.runs[e.sets[k].members.front()];
    const double error = s.runs > 1 ? s.seed_sem : s.within_sem;
    if (!std::isfinite(s.mean) || first.stats[0].first_used >= first.drop.size()) continue;
    LineSeries mean;
    mean.title = "";  // the caption says what the bands are
    mean.colour = set_colour(k);
    mean.x = {first.drop[first.stats[0].first_used], first.drop.back()};
    mean.y = {s.mean, s.mean};
    if (std::isfinite(error))
      mean.y_low = {s.mean - error, s.mean - error}, mean.y_high = {s.mean + error, s.mean + error};
    spec.lines.push_back(std::move(mean));
  }
  return spec;
}

void run(const SlopeOptions& o, const AnalyzeIo& io) {
  Selection selection = open_selection(o.db, io, "slope");
  auto ensembles = load_slope_ensembles(selection.reader, selection.runs, o.transient);
  if (!ensembles) cli::fail(io, "slope", ensembles.error());
  const AnalysisIdentity identity{"slope", store::dump_json({{"transient", o.transient}}),
                                  selection.run_ids()};
  if (!o.db.json) print_table(io.out, o, *ensembles);
  store_and_report(o.db, io, identity, result_json(*ensembles));
  if (!o.db.no_plot)
    write_plot_or_fail(slope_plot(o, *ensembles, describe_source(o.db.database, identity.run_ids)),
                       plot_prefix(o.db, "slope"), io, "slope", o.db.json);
}

}  // namespace

void register_slope_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<SlopeOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "slope", "Slope Φ against grains dropped per run, and per parameter set over seeds");
  add_database_options(*sub, options->db);
  sub->add_option("--transient", options->transient,
                  "Fraction of each run's drops left out at the start as the transient")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
