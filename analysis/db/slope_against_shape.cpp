// A set without an error bar is left out and named rather than failing the whole figure: the
// other sets' points and fits stand on their own, and a study in progress (a shape with one
// seed done) can still be looked at. Its mean alone cannot enter a weighted fit.
#include "analysis/db/slope_against_shape.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace sandpile::analysis::db {

std::vector<ShapePoint> SlopeAgainstShape::points() const {
  std::vector<ShapePoint> out;
  for (const auto& s : composite) out.push_back(s.point);
  return out;
}

Result<SlopeAgainstShape> slope_against_shape(const SlopeEnsembles& ensembles,
                                              SlopeEstimator estimator) {
  SlopeAgainstShape out;
  double round_sum = 0, round_weight = 0;
  for (std::size_t k = 0; k < ensembles.sets.size(); ++k) {
    const EnsembleSlope& s = ensembles.sets[k].stats[static_cast<std::size_t>(estimator)];
    const RunRow& first = ensembles.first_run(ensembles.sets[k]);
    const bool round = first.model == "disk";
    const double error = ensemble_error(s);
    if (!(std::isfinite(s.mean) && std::isfinite(error) && error > 0)) {
      out.left_out.push_back({k, round, first.l_over_r, first.id});
      continue;
    }
    ShapeSet set{k, s.runs, {first.l_over_r, 0, s.mean, error, ShapeBranch::lower}};
    if (round) {
      round_sum += s.mean / (error * error), round_weight += 1 / (error * error);
      out.round.push_back(set);
      continue;
    }
    if (first.l_over_r < min_shape_ratio)
      return AnalysisError{
          fmt::format("run {}: L/r = {} < 2 has no shape value", first.id, first.l_over_r)};
    set.point.shape = shape_value(first.l_over_r);
    set.point.branch = shape_branch(first.l_over_r);
    out.composite.push_back(set);
  }
  if (round_weight > 0) {
    out.round_mean_deg = round_sum / round_weight;
    out.round_error_deg = 1 / std::sqrt(round_weight);
  }
  out.fits = fit_slope_against_shape(out.points());
  return out;
}

namespace {

std::vector<PointSeries> branch_series(const SlopeAgainstShape& figure) {
  std::vector<PointSeries> out;
  for (ShapeBranch branch : {ShapeBranch::lower, ShapeBranch::upper}) {
    PointSeries series;
    series.title =
        branch == ShapeBranch::lower ? "lower branch, L/r <= 9.657" : "upper branch, L/r > 9.657";
    for (const auto& set : figure.composite)
      if (set.point.branch == branch)
        series.x.push_back(set.point.shape), series.y.push_back(set.point.slope_deg),
            series.y_error.push_back(set.point.error_deg);
    out.push_back(std::move(series));
  }
  return out;
}

std::optional<LineSeries> round_line(const SlopeAgainstShape& figure, double s_low, double s_high) {
  const double mean = figure.round_mean_deg, error = figure.round_error_deg;
  if (!std::isfinite(mean)) return std::nullopt;
  return LineSeries{"round grains",
                    {s_low, s_high},
                    {mean, mean},
                    {mean - error, mean - error},
                    {mean + error, mean + error}};
}

LineSeries fit_series(const std::string& title, const LinearFit& f, double s_low, double s_high) {
  LineSeries line;
  line.title = title;
  for (int i = 0; i <= 40; ++i) {
    const double s = s_low + (s_high - s_low) * i / 40.0;
    line.x.push_back(s), line.y.push_back(f.predict(s));
    line.y_low.push_back(f.predict(s) - 1.96 * f.prediction_error(s));
    line.y_high.push_back(f.predict(s) + 1.96 * f.prediction_error(s));
  }
  return line;
}

}  // namespace

PlotSpec shape_plot(const SlopeAgainstShape& figure, std::string title, const std::string& source) {
  PlotSpec spec;
  spec.title = std::move(title);
  spec.x_label = "shape value S";
  spec.y_label = "slope Φ [deg]";
  spec.caption =
      source +
      "; error bars: s.e. over seeds or within runs, the larger; bands: 95 % of the fitted line";
  double s_low = 0, s_high = shape_peak_value();
  const std::vector<ShapePoint> points = figure.points();
  if (!points.empty()) {
    auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                        [](auto& a, auto& b) { return a.shape < b.shape; });
    s_low = lo->shape, s_high = hi->shape;
  }
  spec.points = branch_series(figure);
  const ShapeFits& fits = figure.fits;
  if (fits.lower.fit)
    spec.lines.push_back(fit_series("fit, lower branch", *fits.lower.fit, s_low, s_high));
  if (fits.upper.fit)
    spec.lines.push_back(fit_series("fit, upper branch", *fits.upper.fit, s_low, s_high));
  if (fits.combined.fit)
    spec.lines.push_back(
        fit_series(fmt::format("fit, both: a = {:.0f} ± {:.0f}", fits.combined.fit->slope,
                               fits.combined.fit->slope_error),
                   *fits.combined.fit, s_low, s_high));
  if (auto line = round_line(figure, s_low, s_high)) spec.lines.push_back(*line);
  return spec;
}

}  // namespace sandpile::analysis::db
