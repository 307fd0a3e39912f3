// The agreement rules of the report's table; the header says why each is what it is.
#include "analysis/reproduce/agreement.hpp"

#include <cmath>

namespace sandpile::reproduce {
namespace {

bool finite(analysis::Interval ci) {
  return std::isfinite(ci.low) && std::isfinite(ci.high);
}

}  // namespace

std::string_view verdict_text(Verdict verdict) {
  switch (verdict) {
    case Verdict::agree:
      return "reproduced";
    case Verdict::disagree:
      return "**not reproduced**";
    case Verdict::undetermined:
      return "undetermined";
    case Verdict::erratum:
      return "erratum";
    case Verdict::not_meaningful:
      return "not meaningful";
  }
  return "undetermined";
}

double deviation_in_sigmas(double ours, double sigma, double paper, double paper_half_digit) {
  if (!std::isfinite(ours) || !std::isfinite(sigma) || sigma < 0) return std::nan("");
  const double scale = std::sqrt(sigma * sigma + paper_half_digit * paper_half_digit);
  if (scale == 0) return ours == paper ? 0.0 : std::copysign(INFINITY, ours - paper);
  return (ours - paper) / scale;
}

Verdict compare_value(double ours, double sigma, double paper, double paper_half_digit) {
  const double d = deviation_in_sigmas(ours, sigma, paper, paper_half_digit);
  if (std::isnan(d)) return Verdict::undetermined;
  if (std::fabs(d) > agreement_sigmas) return Verdict::disagree;  // however wide, it excludes it
  if (paper != 0 && agreement_sigmas * sigma > decisive_fraction * std::fabs(paper))
    return Verdict::undetermined;
  return Verdict::agree;
}

Verdict negligible(analysis::Interval ci95, double margin) {
  if (!finite(ci95) || !(margin >= 0)) return Verdict::undetermined;
  if (-margin <= ci95.low && ci95.high <= margin) return Verdict::agree;
  if (ci95.low > margin || ci95.high < -margin) return Verdict::disagree;
  return Verdict::undetermined;
}

Verdict decreases(analysis::Interval ci95, double margin) {
  if (!finite(ci95) || !(margin >= 0)) return Verdict::undetermined;
  if (ci95.high < 0) return Verdict::agree;
  if (ci95.low >= -margin) return Verdict::disagree;
  return Verdict::undetermined;
}

Verdict exceeds(double larger, double smaller, double sigma, double margin) {
  if (!std::isfinite(larger) || !std::isfinite(smaller) || !std::isfinite(sigma) ||
      !std::isfinite(margin))
    return Verdict::undetermined;
  const double d = larger - smaller;
  if (d > agreement_sigmas * sigma) return Verdict::agree;
  if (d + agreement_sigmas * sigma < margin) return Verdict::disagree;
  return Verdict::undetermined;
}

Verdict exceeds_interval(analysis::Interval ci95, double margin) {
  if (!finite(ci95) || !std::isfinite(margin)) return Verdict::undetermined;
  if (ci95.low > 0) return Verdict::agree;
  if (ci95.high < margin) return Verdict::disagree;
  return Verdict::undetermined;
}

analysis::Interval interval95(double value, double sigma) {
  return {value - 1.96 * sigma, value + 1.96 * sigma};
}

double distance_to_decide_negligible(double value, double margin) {
  if (!std::isfinite(value) || !(margin >= 0)) return std::nan("");
  return std::fabs(std::fabs(value) - margin);
}

double distance_to_decide_exceeds(double d, double margin) {
  if (!std::isfinite(d) || !std::isfinite(margin)) return std::nan("");
  return d > margin / 2 ? d : margin - d;
}

Verdict majority(int hits, int total) {
  if (total < min_majority_total || hits < 0 || hits > total) return Verdict::undetermined;
  // Wilson score interval, z = 1.96.
  const double n = total, p = hits / n, z = 1.96;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  if (centre - half > 0.5) return Verdict::agree;
  if (centre + half < 0.5) return Verdict::disagree;
  return Verdict::undetermined;
}

Verdict irregular_losses(double interval_cv, double amount_cv, int losing_drops) {
  if (losing_drops < 3) return Verdict::undetermined;
  const bool timing = std::isfinite(interval_cv) && interval_cv >= irregular_cv;
  const bool amounts = std::isfinite(amount_cv) && amount_cv >= irregular_cv;
  if (timing || amounts) return Verdict::agree;
  return std::isfinite(interval_cv) || std::isfinite(amount_cv) ? Verdict::disagree
                                                                : Verdict::undetermined;
}

Verdict power_law_not_rejected(double gof_p, int n_tail) {
  if (!std::isfinite(gof_p) || n_tail < min_tail) return Verdict::undetermined;
  return gof_p >= power_law_p_threshold ? Verdict::agree : Verdict::disagree;
}

namespace {

bool significant(double ratio, double p, bool positive) {
  return std::isfinite(ratio) && (positive ? ratio > 0 : ratio < 0) && std::isfinite(p) &&
         p < power_law_p_threshold;
}

}  // namespace

bool clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                       double ratio_lognormal, double p_lognormal) {
  return std::isfinite(gof_p) && gof_p >= power_law_p_threshold &&
         significant(ratio_exponential, p_exponential, true) &&
         significant(ratio_lognormal, p_lognormal, true);
}

Verdict not_clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                              double ratio_lognormal, double p_lognormal, int n_tail) {
  if (!std::isfinite(gof_p)) return Verdict::undetermined;
  if (clearly_power_law(gof_p, ratio_exponential, p_exponential, ratio_lognormal, p_lognormal))
    return Verdict::disagree;
  if (gof_p < power_law_p_threshold || significant(ratio_exponential, p_exponential, false) ||
      significant(ratio_lognormal, p_lognormal, false))
    return Verdict::agree;
  return n_tail >= min_tail ? Verdict::agree : Verdict::undetermined;
}

}  // namespace sandpile::reproduce
