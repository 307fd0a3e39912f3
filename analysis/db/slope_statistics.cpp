// Why the trend error is inflated: Φ after drop n+1 is Φ after drop n plus a small change, so
// ordinary least squares, which assumes independent residuals, would call almost any wobble a
// significant trend. The variance of the fitted slope grows by about 2τ_int of the residuals.
#include "analysis/db/slope_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gsl/gsl_cdf.h>

#include "analysis/block_average.hpp"

namespace sandpile::analysis::db {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Trend no_trend() {
  return {nan, nan, {nan, nan}, nan};
}

Trend t_interval(double slope, double error, double dof) {
  const double t = gsl_cdf_tdist_Pinv(0.975, std::max(1.0, dof));
  return {slope, error, {slope - t * error, slope + t * error}, dof};
}

Trend corrected_trend(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3 || std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); }))
    return no_trend();
  const LinearFit fit = fit_line(x, y);
  double tau = 0.5;  // uncorrelated residuals
  if (x.size() >= 8) {
    std::vector<double> residuals(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) residuals[i] = y[i] - fit.predict(x[i]);
    tau = std::max(0.5, integrated_autocorrelation(residuals).tau_int);
  }
  const double effective = static_cast<double>(x.size()) / (2 * tau);
  return t_interval(fit.slope, fit.slope_error * std::sqrt(2 * tau), effective - 2);
}

}  // namespace

SeriesSlope analyse_slope_series(std::span<const double> drop, std::span<const double> slope_deg,
                                 double transient_fraction) {
  if (drop.size() != slope_deg.size())
    throw std::invalid_argument("analyse_slope_series: drop and slope lengths differ");
  if (!(transient_fraction >= 0 && transient_fraction < 1))
    throw std::invalid_argument("analyse_slope_series: transient fraction must be in [0, 1)");
  SeriesSlope s;
  s.drops = drop.size();
  s.first_used =
      static_cast<std::size_t>(std::floor(transient_fraction * static_cast<double>(s.drops)));
  std::vector<double> x, y;
  for (std::size_t i = s.first_used; i < s.drops; ++i)
    if (std::isfinite(slope_deg[i])) x.push_back(drop[i]), y.push_back(slope_deg[i]);
  s.used = y.size();
  s.mean = nan, s.sem = nan, s.sem_method = "too short";
  if (!y.empty()) {
    double sum = 0;
    for (double v : y) sum += v;
    s.mean = sum / static_cast<double>(y.size());
  }
  if (y.size() >= 32) {
    const BlockAverage b = block_average(y);
    s.sem = b.sem;
    s.sem_method = b.plateau_found ? "blocking" : "blocking (no plateau: lower bound)";
  } else if (y.size() >= 8) {
    s.sem = integrated_autocorrelation(y).sem;
    s.sem_method = "tau_int";
  }
  s.trend = corrected_trend(x, y);
  return s;
}

EnsembleSlope combine_seeds(std::span<const SeriesSlope> runs) {
  EnsembleSlope e;
  e.runs = runs.size();
  e.mean = e.seed_sd = e.seed_sem = e.within_sem = nan;
  e.trend = no_trend();
  if (runs.empty()) return e;
  const double k = static_cast<double>(runs.size());
  double sum = 0, sum_sem2 = 0, trend_sum = 0;
  for (const auto& r : runs) sum += r.mean, sum_sem2 += r.sem * r.sem, trend_sum += r.trend.slope;
  e.mean = sum / k;
  e.within_sem = std::sqrt(sum_sem2) / k;
  if (runs.size() == 1) {
    e.trend = runs.front().trend;
    return e;
  }
  const double trend_mean = trend_sum / k;
  double ss = 0, trend_ss = 0;
  for (const auto& r : runs) {
    ss += (r.mean - e.mean) * (r.mean - e.mean);
    trend_ss += (r.trend.slope - trend_mean) * (r.trend.slope - trend_mean);
  }
  e.seed_sd = std::sqrt(ss / (k - 1));
  e.seed_sem = e.seed_sd / std::sqrt(k);
  e.trend = t_interval(trend_mean, std::sqrt(trend_ss / (k - 1)) / std::sqrt(k), k - 1);
  return e;
}

double ensemble_error(const EnsembleSlope& s) {
  if (s.runs < 2 || !std::isfinite(s.seed_sem)) return s.within_sem;
  return std::isfinite(s.within_sem) ? std::max(s.seed_sem, s.within_sem) : s.seed_sem;
}

}  // namespace sandpile::analysis::db
