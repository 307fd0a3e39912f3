// Fig. 10 (the shape value S against L/r, geometry alone, with the printed Eq. 17 against the
// density rule computed from areas) and Fig. 11 (the slope against S on both branches, the
// round-grain reference and the fitted a of Φ = a·S + b).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include "analysis/db/slope_against_shape.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/row_names.hpp"
#include "analysis/reproduce/shape_verdicts.hpp"
#include "engine/state/grain_geometry.hpp"

namespace sandpile::reproduce {
namespace {

// Eq. 17 as printed, both branches (SPEC 8.4: the second is garbled), for the comparison.
double printed_eq17_upper(double s, double s0) {
  return (2 - s) * (2 - s) / ((2 - s0) * (2 - s0)) * (4 * s0 * s0 - 4 * s0 + 2) /
         (4 * s * s - 4 * s + 2);
}
double printed_eq17_lower(double s, double s0) {
  const double c = 12 * std::numbers::sqrt2 - 24, k = 15 - 10 * std::numbers::sqrt2;
  return (4 * s * s - 16 * s0 * s0 + c * s0 + k) / (4 * s0 * s0 - 16 * s * s + c * s + k);
}

}  // namespace

FigureSection reproduce_fig10(const ReproduceContext& ctx) {
  using namespace analysis;
  FigureSection section{FigureId::fig10, "Fig. 10: shape value against L/r", "", {}};
  PlotSpec spec;
  spec.title = "Shape value S against L/r (Fig. 10, Eq. 14-16)";
  spec.x_label = "L/r";
  spec.y_label = "shape value S";
  spec.caption = "geometry alone: engine/state/grain_geometry.hpp";
  LineSeries lower{"L/r <= 9.657", {}, {}, {}, {}}, upper{"L/r >= 9.657", {}, {}, {}, {}};
  for (int i = 0; i <= 380; ++i) {
    const double a = 2.0 + 0.1 * i;
    auto& line = a <= shape_peak_ratio ? lower : upper;
    line.x.push_back(a), line.y.push_back(shape_value(a));
  }
  upper.x.insert(upper.x.begin(), shape_peak_ratio),
      upper.y.insert(upper.y.begin(), shape_peak_value());
  spec.lines = {lower, upper};
  spec.points.push_back(
      {"paper: S(2), S(4), S_m", {2.0, 4.0, shape_peak_ratio}, {0.172, 0.216, 0.2555}, {}});
  section.body =
      "S = 1 − R_min/R_max (Eq. 14–16) from the geometry of the five-disk grain; no runs.\n\n" +
      ctx.plot(spec, "fig10-shape-value", "Fig. 10: shape value against L/r") + "\n\n";
  struct Check {
    std::string what, paper;
    double paper_value, half_digit, ours;
  };
  for (const Check& c : {Check{"S(L/r = 2)", "0.172", 0.172, 5e-4, shape_value(2.0)},
                         Check{"S(L/r = 4)", "0.216", 0.216, 5e-4, shape_value(4.0)},
                         Check{"S_m, the largest S", "0.2555", 0.2555, 5e-5, shape_peak_value()},
                         Check{"L/r of S_m", "9.66", 9.66, 5e-3, shape_peak_ratio}})
    section.rows.push_back({c.what + " (Fig. 10)", c.paper, fmt::format("{:.5f}", c.ours),
                            compare_value(c.ours, 0.0, c.paper_value, c.half_digit),
                            "geometry, Eq. 14–16"});
  // The density rule: the printed branches against ρ0·A(a0)/A(a) from the disk areas.
  const double s16 = shape_value(16), s40 = shape_value(40), s4 = shape_value(4),
               s25 = shape_value(2.5);
  const double area_upper = density_for_constant_mass(1.0, 16, 40);
  const double area_lower = density_for_constant_mass(1.0, 4, 2.5);
  section.rows.push_back({"ρ/ρ0 for L/r = 40 keeping the mass of L/r = 16, Eq. 17 first branch",
                          fmt::format("{:.4f} (printed formula)", printed_eq17_upper(s40, s16)),
                          fmt::format("{:.4f} (disk areas)", area_upper),
                          compare_value(area_upper, 0.0, printed_eq17_upper(s40, s16), 5e-5),
                          "SPEC 8.4"});
  section.rows.push_back({"ρ/ρ0 for L/r = 2.5 keeping the mass of L/r = 4, Eq. 17 second branch",
                          fmt::format("{:.4f} (printed formula)", printed_eq17_lower(s25, s4)),
                          fmt::format("{:.4f} (disk areas)", area_lower),
                          compare_value(area_lower, 0.0, printed_eq17_lower(s25, s4), 5e-5),
                          "the printed second branch is garbled (SPEC 8.4); we use the areas"});
  return section;
}

namespace {

std::string fit_text(const analysis::db::ShapeLine& line) {
  if (!line.fit) return fmt::format("n/a ({} points: too few distinct S for a line)", line.points);
  const auto& f = *line.fit;
  return fmt::format(
      "a = {:.1f} ± {:.1f}°, 95 % [{:.1f}, {:.1f}], b = {:.1f} ± {:.1f}°, χ²/dof "
      "= {:.2f}, {} points",
      f.slope, f.slope_error, f.slope_ci95.low, f.slope_ci95.high, f.intercept, f.intercept_error,
      f.residual_sd * f.residual_sd, line.points);
}

// The fit's σ for the 2σ rule is the half-width of its Student-t 95 % interval over 1.96: with
// three points (one degree of freedom) the standard error alone would claim far too much.
Verdict fit_verdict(const analysis::db::ShapeLine& line) {
  if (!line.fit) return Verdict::undetermined;
  const double sigma = (line.fit->slope_ci95.high - line.fit->slope_ci95.low) / (2 * 1.96);
  return compare_value(line.fit->slope, sigma, analysis::db::paper_shape_slope_deg, 5.0);
}

// The paper draws one straight line through Fig. 11. Whether a line describes the points within
// their errors (the larger of the seed and within-run errors, so none is left too small): the
// weighted fit's χ² on its degrees of freedom, judged by line_verdict; undetermined with fewer
// than two degrees of freedom.
TableRow line_describes_points(const analysis::db::ShapeLine& line, std::string_view name,
                               double largest_error_deg) {
  TableRow row{std::string(name), "a line (Fig. 11)", "n/a", Verdict::undetermined,
               fmt::format("χ² of the weighted fit on its degrees of freedom; reproduced for p ≥ "
                           "0.05 with point errors below {}° (largest here {:.2f}°), not "
                           "reproduced for p < 0.01",
                           slope_resolution_deg, largest_error_deg)};
  if (!line.fit || line.fit->dof < 2) return row;
  const auto& f = *line.fit;
  const double p = gsl_cdf_chisq_Q(f.chi2, static_cast<double>(f.dof));
  row.ours = fmt::format("χ² = {:.1f} on {} dof (χ²/dof = {:.2f}), p = {:.2g}", f.chi2, f.dof,
                         f.chi2 / static_cast<double>(f.dof), p);
  row.verdict = line_verdict(p, largest_error_deg);
  return row;
}

}  // namespace

FigureSection reproduce_fig11(const ReproduceContext& ctx,
                              const std::vector<std::string>& studies) {
  using namespace analysis;
  const std::string heading = "Fig. 11: slope against the shape value";
  if (!std::filesystem::exists(ctx.database))
    return missing_section(FigureId::fig11, heading, "the database does not exist yet");
  auto reader = db::ResultsReader::open(ctx.database);
  if (!reader) return missing_section(FigureId::fig11, heading, reader.error().message);
  const StudyRuns selected = done_runs_of(*reader, studies, ctx.run_ids);
  if (selected.runs.empty())
    return missing_section(FigureId::fig11, heading, "no done runs of its studies yet");
  auto e = db::load_slope_ensembles(*reader, selected.runs, transient_fraction);
  if (!e) return missing_section(FigureId::fig11, heading, e.error().message);

  auto figure = db::slope_against_shape(*e, db::SlopeEstimator::eq13);
  if (!figure) return missing_section(FigureId::fig11, heading, figure.error().message);

  FigureSection section{FigureId::fig11, heading, "", {}};
  const std::vector<db::ShapePoint> points = figure->points();
  const double round_mean = figure->round_mean_deg, round_error = figure->round_error_deg;
  const db::ShapeFits& fits = figure->fits;
  std::string table = "| L/r | S | branch | seeds | Φ [deg] |\n|---|---|---|---|---|\n";
  for (const auto& set : figure->composite) {
    const db::ShapePoint& p = set.point;
    table += fmt::format("| {:g} | {:.4f} | {} | {} | {} |\n", p.l_over_r, p.shape,
                         p.branch == ShapeBranch::lower ? "lower" : "upper", set.runs,
                         value_pm(p.slope_deg, p.error_deg, 2));
  }
  for (const auto& set : figure->round)
    table += fmt::format("| round | – | – | {} | {} |\n", set.runs,
                         value_pm(set.point.slope_deg, set.point.error_deg, 2));
  std::string skipped;
  for (const auto& set : figure->left_out)
    skipped += set.round ? std::string(" round grains (no error of Φ: too few drops or seeds);")
                         : fmt::format(" L/r = {:g} (no error of Φ: too few drops or seeds);",
                                       set.l_over_r);

  // The qualitative rows: three-way tests, so that wide errors say undetermined.
  const auto peak = peak_point(points);
  const auto top = std::max_element(points.begin(), points.end(),
                                    [](auto& a, auto& b) { return a.slope_deg < b.slope_deg; });
  if (!peak || top == points.end()) {
    section.rows.push_back({"Φ largest at S_m (L/r = 9.657)", "yes", "n/a (no set at S_m)",
                            Verdict::undetermined, ""});
  } else {
    const db::ShapePoint& p = points[*peak];
    section.rows.push_back(
        {"Φ largest at S_m (L/r = 9.657)", "yes",
         fmt::format("Φ(S_m) = {}; largest: L/r = {:g}, {}",
                     value_pm(p.slope_deg, p.error_deg, 2, "°"), top->l_over_r,
                     value_pm(top->slope_deg, top->error_deg, 2, "°")),
         largest_at_peak(points),
         "criterion: reproduced if every other shape is flatter by more than 2σ, not reproduced "
         "if one is steeper by more than 2σ"});
    const BetweenCount between = between_round_and_peak(points, round_mean, round_error);
    section.rows.push_back(
        {std::string(row_name::between_round_and_peak), "yes",
         fmt::format("round grains {}; of {} shapes {} steeper than them by more than 2σ, {} "
                     "flatter, {} steeper than Φ(S_m)",
                     value_pm(round_mean, round_error, 2, "°"), points.size(), between.above_round,
                     between.below_round, between.above_peak),
         between.verdict,
         "criterion: reproduced if every shape is steeper than the round grains by more than 2σ "
         "and none steeper than Φ(S_m); not reproduced if one is flatter than the round grains "
         "or steeper than Φ(S_m) by more than 2σ"});
  }
  section.rows.push_back(
      {std::string(row_name::shape_slope_both), "≈ 130°", fit_text(fits.combined),
       fit_verdict(fits.combined),
       "weights 1/se², scaled by χ²/dof; σ = 95 % half-width / 1.96; 130 read as ± 5"});
  section.rows.push_back({"a in Φ = a·S + b, lower branch (L/r < 9.657)", "≈ 130°",
                          fit_text(fits.lower), fit_verdict(fits.lower), ""});
  double largest_error = 0;
  for (const auto& p : points) largest_error = std::max(largest_error, p.error_deg);
  section.rows.push_back(
      line_describes_points(fits.combined, row_name::line_fits_both, largest_error));
  section.rows.push_back(
      line_describes_points(fits.lower, row_name::line_fits_lower, largest_error));
  double low = INFINITY, high = -INFINITY;
  for (const auto& p : points) low = std::min(low, p.slope_deg), high = std::max(high, p.slope_deg);
  const BandCount band = within_band(points, 13.0, 23.0, 0.5);  // "13°": δ = 0.5°
  section.rows.push_back(
      {std::string(row_name::mean_over_shapes), "13° … 23°",
       points.empty()
           ? "n/a"
           : fmt::format("{:.1f}° … {:.1f}° ({} of {} shapes within 12.5–23.5° at 2σ, {} outside)",
                         low, high, band.inside, points.size(), band.outside),
       band.verdict, "experiment ≈ 25° (Bretz et al.)"});

  section.body = fmt::format(
      "One point per shape: the mean over seeds of each run's Φ (Eq. 11–13) after the first "
      "{:.0f} % of its drops, error the larger of the standard error over seeds and the "
      "within-run one (blocking). Every grain keeps the mass of the L/r = 4 grain. Weighted "
      "straight-line fits "
      "Φ = a·S + b per branch and over both, covariance scaled by χ²/dof, Student-t "
      "intervals.\n\n{}\n",
      100 * transient_fraction, table);
  if (!skipped.empty()) section.body += "Left out:" + skipped + "\n\n";
  section.body += fmt::format("- both branches: {}\n- lower branch: {}\n- upper branch: {}\n\n",
                              fit_text(fits.combined), fit_text(fits.lower), fit_text(fits.upper));
  PlotSpec spec;
  spec.title = "Slope against shape value (Fig. 11)";
  spec.x_label = "shape value S";
  spec.y_label = "slope Φ [deg]";
  std::vector<std::string> ids;
  for (const auto& r : selected.runs) ids.push_back(r.id);
  spec.caption = db::describe_source(ctx.database, ids) +
                 "; error bars: s.e. over seeds or within runs, the larger";
  spec.points = db::branch_series(*figure);
  const double s_low = 0.0, s_high = shape_peak_value() + 0.01;
  if (fits.combined.fit) {
    LineSeries line{
        fmt::format("fit, both branches: a = {:.0f}", fits.combined.fit->slope), {}, {}, {}, {}};
    for (double s :
         {points.empty() ? s_low
                         : std::min_element(points.begin(), points.end(),
                                            [](auto&a, auto&b) { return a.shape < b.shape; })
                               ->shape,
          s_high})
      line.x.push_back(s), line.y.push_back(fits.combined.fit->predict(s));
    spec.lines.push_back(line);
  }
  if (auto line = db::round_line(*figure, s_low, s_high)) spec.lines.push_back(*line);
  section.body +=
      ctx.plot(spec, "fig11-slope-vs-shape", "Fig. 11: slope against shape value") + "\n";
  return section;
}

}  // namespace sandpile::reproduce
