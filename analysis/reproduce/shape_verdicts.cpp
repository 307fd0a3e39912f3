// Fig. 11's qualitative rows; the header says what each decides.
#include "analysis/reproduce/shape_verdicts.hpp"

#include <cmath>

#include "engine/state/grain_geometry.hpp"

namespace sandpile::reproduce {

using analysis::db::ShapePoint;

std::optional<std::size_t> peak_point(std::span<const ShapePoint> points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::fabs(points[i].l_over_r - shape_peak_ratio) < 1e-2) return i;
  return std::nullopt;
}

Verdict largest_at_peak(std::span<const ShapePoint> points) {
  const auto peak = peak_point(points);
  if (!peak || points.size() < 2) return Verdict::undetermined;
  const ShapePoint& p = points[*peak];
  bool all_flatter = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == *peak) continue;
    const ShapePoint& q = points[i];
    const double sigma = std::hypot(p.error_deg, q.error_deg);
    if (exceeds(q.slope_deg, p.slope_deg, sigma) == Verdict::agree) return Verdict::disagree;
    all_flatter = all_flatter && exceeds(p.slope_deg, q.slope_deg, sigma) == Verdict::agree;
  }
  return all_flatter ? Verdict::agree : Verdict::undetermined;
}

BetweenCount between_round_and_peak(std::span<const ShapePoint> points, double round_mean,
                                    double round_error) {
  BetweenCount c;
  const auto peak = peak_point(points);
  if (!peak || !std::isfinite(round_mean) || !std::isfinite(round_error)) return c;
  const ShapePoint& p = points[*peak];
  for (const auto& q : points) {
    const Verdict over_round =
        exceeds(q.slope_deg, round_mean, std::hypot(q.error_deg, round_error));
    c.above_round += over_round == Verdict::agree;
    c.below_round += over_round == Verdict::disagree;
    c.above_peak +=
        exceeds(q.slope_deg, p.slope_deg, std::hypot(q.error_deg, p.error_deg)) == Verdict::agree;
  }
  const int n = static_cast<int>(points.size());
  c.verdict = c.below_round > 0 || c.above_peak > 0 ? Verdict::disagree
              : c.above_round == n                  ? Verdict::agree
                                                    : Verdict::undetermined;
  return c;
}

BandCount within_band(std::span<const ShapePoint> points, double low_deg, double high_deg,
                      double half_digit_deg) {
  BandCount c;
  if (points.empty()) return c;
  const double band_lo = low_deg - half_digit_deg, band_hi = high_deg + half_digit_deg;
  for (const auto& q : points) {
    const double margin = agreement_sigmas * q.error_deg;
    if (!std::isfinite(q.slope_deg) || !std::isfinite(margin)) continue;
    const double lo = q.slope_deg - margin, hi = q.slope_deg + margin;
    c.inside += lo >= band_lo && hi <= band_hi;
    c.outside += hi < band_lo || lo > band_hi;
  }
  const int n = static_cast<int>(points.size());
  c.verdict = c.outside > 0   ? Verdict::disagree
              : c.inside == n ? Verdict::agree
                              : Verdict::undetermined;
  return c;
}

Verdict line_verdict(double p, double largest_error_deg) {
  if (!std::isfinite(p)) return Verdict::undetermined;
  if (p < 0.01) return Verdict::disagree;
  return p >= 0.05 && largest_error_deg < slope_resolution_deg ? Verdict::agree
                                                               : Verdict::undetermined;
}

}  // namespace sandpile::reproduce
