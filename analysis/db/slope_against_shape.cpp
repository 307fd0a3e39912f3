// A set without an error bar is left out and named rather than failing the whole figure: the
// other sets' points and fits stand on their own, and a study in progress (a shape with one
// seed done) can still be looked at. Its mean alone cannot enter a weighted fit.
#include "analysis/db/slope_against_shape.hpp"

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

}  // namespace sandpile::analysis::db
