// Fig. 10 (the shape value S against L/r, geometry alone, with the printed Eq. 17 against the
// density rule computed from areas) and Fig. 11 (the slope against S on both branches, the
// round-grain reference and the fitted a of Φ = a·S + b).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include "analysis/db/slope_against_shape.hpp"
#include "analysis/few_seeds.hpp"
#include "analysis/lack_of_fit.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/row_names.hpp"
#include "analysis/reproduce/shape_verdicts.hpp"
#include "analysis/seeds_to_decide.hpp"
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

// A printed formula that disagrees with the rule the paper states for it is a misprint, not a
// result: an erratum.
Verdict erratum_unless_equal(double computed, double printed) {
  const Verdict v = compare_value(computed, 0.0, printed, 5e-5);
  return v == Verdict::disagree ? Verdict::erratum : v;
}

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
                          erratum_unless_equal(area_lower, printed_eq17_lower(s25, s4)),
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

// The paper draws one straight line through Fig. 11. Whether a line describes the points: the
// lack-of-fit F test (lack_of_fit.hpp), the scatter of the shapes' means about the line against
// the seed spread pooled over the shapes, judged by line_verdict; undetermined with fewer than
// three shapes.
struct LineTest {
  TableRow row;
  std::optional<analysis::LackOfFit> f;
};

LineTest line_describes_points(const std::vector<analysis::Group>& groups, std::string_view name,
                               double largest_error_deg, std::size_t seeds) {
  LineTest out{{std::string(name), "a line (Fig. 11)", "n/a", Verdict::undetermined,
                fmt::format("lack-of-fit F test against the seed spread pooled over the shapes; "
                            "reproduced for p ≥ 0.05 with point errors below {}° (largest here "
                            "{:.2f}°), not reproduced for p < 0.01",
                            slope_resolution_deg, largest_error_deg)},
               std::nullopt};
  if (groups.size() < 3) return out;
  try {
    out.f = analysis::lack_of_fit(groups);
  } catch (const std::invalid_argument&) {
    return out;
  }
  const auto& f = *out.f;
  out.row.ours = fmt::format("F({:.0f}, {:.0f}) = {:.2f}, p = {:.2g} (pooled seed sd {:.2f}°)",
                             f.df_lack, f.df_pure, f.f_statistic, f.p_value, f.pooled_sd);
  out.row.verdict = line_verdict(f.p_value, largest_error_deg);
  if (out.row.verdict == Verdict::undetermined) {
    if (f.f_statistic > 1) {
      // Rejecting the line is the decision the measured F points to.
      const auto k = analysis::seeds_to_reject_line(f.f_statistic, f.groups, seeds, 0.01);
      out.row.to_decide =
          k ? fmt::format(
                  "{} seeds per shape ({} more) would reject the line at p < 0.01 with "
                  "80 % power, if the shapes' means lie off it as measured",
                  *k, *k > seeds ? *k - seeds : 0)
            : fmt::format("more than {} seeds per shape would be needed to reject the line",
                          analysis::max_seeds);
    } else {
      // No lack of fit seen: the line passes when the errors are below the resolution.
      const double factor = largest_error_deg / slope_resolution_deg;
      out.row.to_decide = fmt::format(
          "about {:.0f} seeds per shape to bring the largest point error below {}°",
          std::ceil(static_cast<double>(seeds) * factor * factor), slope_resolution_deg);
    }
  }
  return out;
}

// A weighted line (relative weights, t intervals) through the points with lo ≤ L/r ≤ hi on the
// branch(es) given: the slope of Φ against S over part of the range.
std::string sub_range_slope(const std::vector<analysis::db::ShapePoint>& points, double lo,
                            double hi, std::optional<ShapeBranch> branch, std::string_view label) {
  std::vector<double> x, y, w;
  for (const auto& p : points)
    if (p.l_over_r >= lo - 1e-9 && p.l_over_r <= hi + 1e-9 && (!branch || p.branch == *branch))
      x.push_back(p.shape), y.push_back(p.slope_deg), w.push_back(1 / (p.error_deg * p.error_deg));
  if (x.size() < 3) return "";
  const auto fit = analysis::fit_line_weighted(x, y, w, analysis::WeightScale::relative);
  return fmt::format("{} ({} shapes): a = {:.0f}, 95 % [{:.0f}, {:.0f}]", label, x.size(),
                     fit.slope, fit.slope_ci95.low, fit.slope_ci95.high);
}

// The shapes' slopes with their errors widened to Student t on their seeds: what the 2σ tests
// of the qualitative rows compare, since each error rests on a handful of seeds.
std::vector<analysis::db::ShapePoint> t_scaled(const analysis::db::SlopeAgainstShape& figure) {
  std::vector<analysis::db::ShapePoint> points;
  for (const auto& set : figure.composite) {
    auto p = set.point;
    if (set.runs >= 2)
      p.error_deg = analysis::t_scaled_sigma(p.error_deg, static_cast<double>(set.runs - 1));
    points.push_back(p);
  }
  return points;
}

// Each shape's seeds: one group of the lack-of-fit test, at its S.
std::vector<analysis::Group> groups_of(const analysis::db::SlopeEnsembles& e,
                                       const analysis::db::SlopeAgainstShape& figure,
                                       bool lower_only) {
  std::vector<analysis::Group> groups;
  for (const auto& set : figure.composite) {
    if (lower_only && set.point.branch != ShapeBranch::lower) continue;
    analysis::Group g{set.point.shape, {}};
    for (std::size_t m : e.sets[set.set].members) {
      const double phi = e.runs[m].stats[0].mean;
      if (std::isfinite(phi)) g.values.push_back(phi);
    }
    if (!g.values.empty()) groups.push_back(std::move(g));
  }
  return groups;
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
  const std::vector<db::ShapePoint> tested = t_scaled(*figure);
  const double round_mean = figure->round_mean_deg;
  std::size_t round_seeds = 0;
  for (const auto& set : figure->round) round_seeds += set.runs;
  const double round_error =
      figure->round.size() == 1 && round_seeds >= 2
          ? analysis::t_scaled_sigma(figure->round_error_deg, static_cast<double>(round_seeds - 1))
          : figure->round_error_deg;
  std::size_t seeds = 0;
  for (const auto& set : figure->composite) seeds = std::max(seeds, set.runs);
  std::vector<db::RunRow> composite_runs;
  for (const auto& r : selected.runs)
    if (r.model != "disk") composite_runs.push_back(r);
  const std::string integrator = integrator_of(ctx.database, composite_runs);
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
    TableRow peak_row{
        "Φ largest at S_m (L/r = 9.657)", "yes",
        fmt::format("Φ(S_m) = {}; largest: L/r = {:g}, {}",
                    value_pm(p.slope_deg, p.error_deg, 2, "°"), top->l_over_r,
                    value_pm(top->slope_deg, top->error_deg, 2, "°")),
        largest_at_peak(tested),
        "criterion: reproduced if every other shape is flatter by more than 2σ, not reproduced "
        "if one is steeper by more than 2σ (σ with t on each shape's seeds)"};
    if (peak_row.verdict == Verdict::undetermined) {
      // Taking the measured slopes as true: a shape steeper than S_m decides the row (not
      // reproduced) once it separates, the steepest first; if none is steeper, every shape
      // must separate, the nearest last.
      const db::ShapePoint* nearest = nullptr;
      if (&*top != &p) {
        nearest = &*top;
      } else {
        for (std::size_t i = 0; i < points.size(); ++i)
          if (i != *peak && (!nearest || std::fabs(points[i].slope_deg - p.slope_deg) <
                                             std::fabs(nearest->slope_deg - p.slope_deg)))
            nearest = &points[i];
      }
      if (nearest) {
        const double root = std::sqrt(static_cast<double>(seeds));
        peak_row.to_decide = to_decide_text(analysis::seeds_each_to_decide(
                                                std::fabs(nearest->slope_deg - p.slope_deg),
                                                p.error_deg * root, nearest->error_deg * root),
                                            seeds, "seeds per shape") +
                             fmt::format(" (L/r = {:g} against S_m)", nearest->l_over_r);
      }
    }
    peak_row.integrator = integrator;
    section.rows.push_back(peak_row);
    const BetweenCount between = between_round_and_peak(tested, round_mean, round_error);
    section.rows.push_back(
        {std::string(row_name::between_round_and_peak), "yes",
         fmt::format("round grains {}; of {} shapes {} steeper than them by more than 2σ, {} "
                     "flatter, {} steeper than Φ(S_m)",
                     value_pm(round_mean, figure->round_error_deg, 2, "°"), points.size(),
                     between.above_round, between.below_round, between.above_peak),
         between.verdict,
         "criterion: reproduced if every shape is steeper than the round grains by more than 2σ "
         "and none steeper than Φ(S_m); not reproduced if one is flatter than the round grains "
         "or steeper than Φ(S_m) by more than 2σ (σ with t on the seeds)",
         "", integrator_of(ctx.database, selected.runs)});
  }
  double largest_error = 0;
  for (const auto& p : points) largest_error = std::max(largest_error, p.error_deg);
  LineTest both = line_describes_points(groups_of(*e, *figure, false), row_name::line_fits_both,
                                        largest_error, seeds);
  LineTest lower = line_describes_points(groups_of(*e, *figure, true), row_name::line_fits_lower,
                                         largest_error, seeds);
  // Over which shapes a line's slope is taken changes it when the points bend: the sub-ranges.
  std::string sub_ranges;
  for (const std::string& part :
       {sub_range_slope(points, 2, 4, ShapeBranch::lower, "lower branch, L/r ≤ 4"),
        sub_range_slope(points, 4, shape_peak_ratio, ShapeBranch::lower, "lower branch, L/r ≥ 4"),
        sub_range_slope(points, 0, shape_peak_ratio, ShapeBranch::lower, "lower branch"),
        sub_range_slope(points, shape_peak_ratio, 1e9, ShapeBranch::upper, "upper branch with S_m"),
        sub_range_slope(points, 0, 1e9, std::nullopt, "both branches")})
    if (!part.empty()) sub_ranges += (sub_ranges.empty() ? "" : "; ") + part;
  // The slope of a line the same points reject is no measurement of the paper's a.
  const auto slope_row = [&](std::string quantity, const db::ShapeLine& line,
                             const LineTest& test) {
    TableRow row{std::move(quantity), "≈ 130°", fit_text(line), fit_verdict(line),
                 "weights 1/se², scaled by χ²/dof; σ = 95 % half-width / 1.96; 130 read as ± 5"};
    row.integrator = integrator;
    if (test.row.verdict == Verdict::disagree) {
      row.verdict = Verdict::not_meaningful;
      row.note = fmt::format("the line is rejected ({}); slopes over sub-ranges: {}", test.row.ours,
                             sub_ranges);
    } else if (row.verdict == Verdict::undetermined && line.fit) {
      // compare_value decides once 2σ ≤ 30 % of 130; σ shrinks as 1/√seeds at best.
      const double sigma = (line.fit->slope_ci95.high - line.fit->slope_ci95.low) / (2 * 1.96);
      const double target = decisive_fraction * analysis::db::paper_shape_slope_deg / 2;
      const double factor = sigma / target;
      row.to_decide = fmt::format(
          "about {:.0f} seeds per shape to bring σ of a below {:.1f}, if it falls as 1/√seeds "
          "(slower if the means scatter about the line beyond their errors)",
          std::ceil(static_cast<double>(seeds) * factor * factor), target);
    }
    return row;
  };
  section.rows.push_back(slope_row(std::string(row_name::shape_slope_both), fits.combined, both));
  section.rows.push_back(
      slope_row("a in Φ = a·S + b, lower branch (L/r < 9.657)", fits.lower, lower));
  both.row.integrator = lower.row.integrator = integrator;
  section.rows.push_back(both.row);
  section.rows.push_back(lower.row);
  double low = INFINITY, high = -INFINITY;
  for (const auto& p : points) low = std::min(low, p.slope_deg), high = std::max(high, p.slope_deg);
  const BandCount band = within_band(tested, 13.0, 23.0, 0.5);  // "13°": δ = 0.5°
  section.rows.push_back(
      {std::string(row_name::mean_over_shapes), "13° … 23°",
       points.empty()
           ? "n/a"
           : fmt::format("{:.1f}° … {:.1f}° ({} of {} shapes within 12.5–23.5° at 2σ, {} outside)",
                         low, high, band.inside, points.size(), band.outside),
       band.verdict, "experiment ≈ 25° (Bretz et al.); σ with t on each shape's seeds", "",
       integrator});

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
  section.body += fmt::format(
      "Whether a line describes the points at all is tested apart: the scatter of the shapes' "
      "means about an unweighted line through all piles against the seed spread pooled over the "
      "shapes (lack-of-fit F test): both branches {}, lower branch {}. Slopes over sub-ranges "
      "(weighted as above): {}.\n\n",
      both.row.ours, lower.row.ours, sub_ranges.empty() ? "none" : sub_ranges);
  std::vector<std::string> ids;
  for (const auto& r : selected.runs) ids.push_back(r.id);
  const PlotSpec spec = db::shape_plot(*figure, "Slope against shape value (Fig. 11)",
                                       db::describe_source(ctx.database, ids));
  section.body +=
      ctx.plot(spec, "fig11-slope-vs-shape", "Fig. 11: slope against shape value") + "\n";
  return section;
}

}  // namespace sandpile::reproduce
