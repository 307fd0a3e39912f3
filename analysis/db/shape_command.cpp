// `sandpile analyze shape RESULTS.sqlite`: Φ against S for both branches (Fig. 11) from the
// per-set ensemble means of `analyze slope`, round grains as a reference line, and the weighted
// fits Φ = a·S + b compared with the paper's a ≈ 130°.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/db/slope_against_shape.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {
namespace {

struct ShapeOptions {
  DatabaseOptions db;
  double transient = 0.5;
  std::string estimator = "slope_deg";
};

using store::Json;

Json fit_json(const ShapeLine& line) {
  if (!line.fit) return {{"points", line.points}, {"fit", nullptr}};
  const LinearFit& f = *line.fit;
  return {{"points", line.points},
          {"a_deg", f.slope},
          {"a_error_deg", f.slope_error},
          {"a_ci95_deg", {f.slope_ci95.low, f.slope_ci95.high}},
          {"b_deg", f.intercept},
          {"b_error_deg", f.intercept_error},
          {"b_ci95_deg", {f.intercept_ci95.low, f.intercept_ci95.high}},
          {"chi2_per_dof", f.residual_sd * f.residual_sd},
          {"dof", f.dof},
          {"paper_deviation_sigma", line.paper_deviation_sigma},
          {"paper_a_in_ci95", line.paper_in_ci95}};
}

Json point_json(const ShapeSet& p) {
  return {{"set", p.set},
          {"runs", p.runs},
          {"l_over_r", p.point.l_over_r},
          {"shape", p.point.shape},
          {"branch", p.point.branch == ShapeBranch::lower ? "lower" : "upper"},
          {"slope_deg", p.point.slope_deg},
          {"error_deg", p.point.error_deg}};
}

Json left_out_json(const LeftOutSet& p) {
  return {{"set", p.set},
          {"model", p.round ? "disk" : "composite"},
          {"l_over_r", p.l_over_r},
          {"run", p.run_id}};
}

void print_line(std::FILE* out, const char* name, const ShapeLine& line) {
  if (!line.fit) {
    fmt::print(out, "  {:<9} {} points: too few distinct S values for a line\n", name, line.points);
    return;
  }
  const LinearFit& f = *line.fit;
  fmt::print(out,
             "  {:<9} {} points  a = {:7.2f} ± {:6.2f} [{:7.2f}, {:7.2f}]  b = {:6.2f} ± {:5.2f} "
             "[{:6.2f}, {:6.2f}]  χ²/dof = {:.2f}  a − 130 = {:+.1f}σ ({})\n",
             name, line.points, f.slope, f.slope_error, f.slope_ci95.low, f.slope_ci95.high,
             f.intercept, f.intercept_error, f.intercept_ci95.low, f.intercept_ci95.high,
             f.residual_sd * f.residual_sd, line.paper_deviation_sigma,
             line.paper_in_ci95 ? "130 inside the 95 % interval" : "130 outside the 95 % interval");
}

void run(const ShapeOptions& o, const AnalyzeIo& io) {
  auto estimator = parse_slope_estimator(o.estimator);
  if (!estimator) cli::fail(io, "shape", estimator.error());
  Selection selection = open_selection(o.db, io, "shape");
  auto ensembles = load_slope_ensembles(selection.reader, selection.runs, o.transient);
  if (!ensembles) cli::fail(io, "shape", ensembles.error());
  auto figure = slope_against_shape(*ensembles, *estimator);
  if (!figure) cli::fail(io, "shape", figure.error());
  const auto& [composite, round, left_out, round_mean, round_error, fits] = *figure;
  const std::vector<ShapePoint> points = figure->points();

  Json composite_json = Json::array(), round_json = Json::array(), left_out_items = Json::array();
  for (const auto& p : composite) composite_json.push_back(point_json(p));
  for (const auto& p : round) round_json.push_back(point_json(p));
  for (const auto& p : left_out) left_out_items.push_back(left_out_json(p));
  const Json result = {{"estimator", o.estimator},
                       {"transient_fraction", o.transient},
                       {"points", composite_json},
                       {"round", round_json},
                       {"left_out", left_out_items},
                       {"round_mean_deg", round_mean},
                       {"round_error_deg", round_error},
                       {"paper_a_deg", paper_shape_slope_deg},
                       {"fits",
                        {{"lower", fit_json(fits.lower)},
                         {"upper", fit_json(fits.upper)},
                         {"combined", fit_json(fits.combined)}}}};
  const AnalysisIdentity identity{
      "shape", store::dump_json({{"estimator", o.estimator}, {"transient", o.transient}}),
      selection.run_ids()};
  if (!o.db.json) {
    fmt::print(io.out, "Slope against shape (Fig. 11): {}, {} runs; {} after the first {:.0f} %\n",
               o.db.database, selection.runs.size(), o.estimator, 100 * o.transient);
    fmt::print(io.out, "  {:<3} {:>7} {:>7} {:<6} {:>4} {:>9} {:>7}\n", "set", "L/r", "S", "branch",
               "runs", "Φ [deg]", "± se");
    for (const auto& p : composite)
      fmt::print(io.out, "  {:<3} {:>7.3f} {:>7.4f} {:<6} {:>4} {:>9.3f} {:>7.3f}\n", p.set,
                 p.point.l_over_r, p.point.shape,
                 p.point.branch == ShapeBranch::lower ? "lower" : "upper", p.runs,
                 p.point.slope_deg, p.point.error_deg);
    for (const auto& p : round)
      fmt::print(io.out, "  {:<3} {:>7} {:>7} {:<6} {:>4} {:>9.3f} {:>7.3f}\n", p.set, "round", "-",
                 "-", p.runs, p.point.slope_deg, p.point.error_deg);
    fmt::print(io.out,
               "Weighted fits Φ = a·S + b (weights 1/se², scaled by χ²/dof; 95 % intervals):\n");
    print_line(io.out, "lower", fits.lower);
    print_line(io.out, "upper", fits.upper);
    print_line(io.out, "combined", fits.combined);
    if (!round.empty())
      fmt::print(io.out, "  round grains: Φ = {:.3f} ± {:.3f} deg\n", round_mean, round_error);
    for (const auto& p : left_out)
      fmt::print(io.out,
                 "  left out: set {} ({}, run {}): no standard error of Φ (one seed and "
                 "too few drops, or identical values); add seeds or drops\n",
                 p.set, p.round ? std::string("round grains") : fmt::format("L/r = {}", p.l_over_r),
                 p.run_id);
  }
  store_and_report(o.db, io, identity, result);
  if (o.db.no_plot) return;
  const PlotSpec spec =
      shape_plot(*figure, fmt::format("Slope against shape (Fig. 11), {}", o.estimator),
                 describe_source(o.db.database, identity.run_ids));
  write_plot_or_fail(spec, plot_prefix(o.db, "shape"), io, "shape", o.db.json);
}

}  // namespace

void register_shape_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<ShapeOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "shape", "Slope Φ against the shape value S (both branches) with weighted line fits");
  add_database_options(*sub, options->db);
  sub->add_option("--transient", options->transient,
                  "Fraction of each run's drops left out at the start as the transient")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  sub->add_option("--estimator", options->estimator, "slope_deg (Eq. 13) or slope_fit_deg")
      ->capture_default_str();
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
