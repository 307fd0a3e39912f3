// The qualitative claims of Fig. 11 as three-way tests on the per-shape slopes: Φ is largest at
// S_m; the composite slopes lie between the round-grain slope and Φ(S_m); the slopes over the
// shapes span 13° … 23°. Each says undetermined when the errors cannot tell the claim from its
// opposite, so that wide errors never pass a claim (the rules in agreement.hpp).
#pragma once

#include <optional>
#include <span>

#include "analysis/db/shape_fit.hpp"
#include "analysis/reproduce/agreement.hpp"

namespace sandpile::reproduce {

// The point at S_m (L/r = 9.657 within 0.01), if measured.
std::optional<std::size_t> peak_point(std::span<const analysis::db::ShapePoint> points);

// "Φ largest at S_m": not reproduced when some other shape is steeper than the S_m point by
// more than 2σ of the difference; reproduced when every other shape is flatter by more than
// 2σ; undetermined otherwise, and without a point at S_m or another shape.
Verdict largest_at_peak(std::span<const analysis::db::ShapePoint> points);

// "Between the round-grain slope and Φ(S_m)": not reproduced when some shape is flatter than the
// round grains or steeper than Φ(S_m) by more than 2σ; reproduced when every shape is steeper
// than the round grains by more than 2σ and none is steeper than Φ(S_m) by more than 2σ;
// undetermined otherwise, and without a round-grain slope or a point at S_m.
struct BetweenCount {
  int above_round = 0;  // shapes steeper than the round grains by more than 2σ
  int below_round = 0;  // flatter than the round grains by more than 2σ
  int above_peak = 0;   // steeper than Φ(S_m) by more than 2σ
  Verdict verdict = Verdict::undetermined;
};
BetweenCount between_round_and_peak(std::span<const analysis::db::ShapePoint> points,
                                    double round_mean, double round_error);

// "Slopes of 13° … 23°" over the shapes, each printed bound carrying δ = 0.5°, so the band is
// [13° − δ, 23° + δ]: not reproduced when some shape's Φ ± 2σ lies wholly outside the band;
// reproduced when every shape's Φ ± 2σ lies within it; undetermined otherwise and without points.
struct BandCount {
  int inside = 0;   // shapes whose interval lies within the band
  int outside = 0;  // shapes whose interval lies wholly outside it
  Verdict verdict = Verdict::undetermined;
};
BandCount within_band(std::span<const analysis::db::ShapePoint> points, double low_deg,
                      double high_deg, double half_digit_deg);

// "Φ = a·S + b", the paper's one line: p, the χ² probability of the weighted fit. Not
// reproduced for p < 0.01; reproduced for p ≥ 0.05 only when every point's error is below the
// resolution of 1°, so that a bend the paper could have seen would have shown; undetermined
// otherwise (wide errors let any curve pass for a line).
Verdict line_verdict(double p, double largest_error_deg);

}  // namespace sandpile::reproduce
