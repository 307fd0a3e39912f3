// The agreement rules of the report's table; the header says why each is what it is.
#include "analysis/reproduce/agreement.hpp"

#include <cmath>

namespace sandpile::reproduce {

std::string_view verdict_text(Verdict verdict) {
  switch (verdict) {
    case Verdict::agree:
      return "yes";
    case Verdict::disagree:
      return "**no**";
    case Verdict::undetermined:
      return "n/a";
  }
  return "n/a";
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
  if (paper != 0 && agreement_sigmas * sigma >= std::fabs(paper)) return Verdict::undetermined;
  return std::fabs(d) <= agreement_sigmas ? Verdict::agree : Verdict::disagree;
}

Verdict interval_contains(analysis::Interval ci95, double value) {
  if (!std::isfinite(ci95.low) || !std::isfinite(ci95.high)) return Verdict::undetermined;
  return ci95.low <= value && value <= ci95.high ? Verdict::agree : Verdict::disagree;
}

Verdict interval_below(analysis::Interval ci95, double value) {
  if (!std::isfinite(ci95.low) || !std::isfinite(ci95.high)) return Verdict::undetermined;
  return ci95.high < value ? Verdict::agree : Verdict::disagree;
}

Verdict exceeds(double larger, double smaller, double sigma) {
  if (!std::isfinite(larger) || !std::isfinite(smaller) || !std::isfinite(sigma))
    return Verdict::undetermined;
  return larger - smaller > agreement_sigmas * sigma ? Verdict::agree : Verdict::disagree;
}

Verdict irregular_losses(double interval_cv, double amount_cv, int losing_drops) {
  if (losing_drops < 3) return Verdict::undetermined;
  const bool timing = std::isfinite(interval_cv) && interval_cv >= irregular_cv;
  const bool amounts = std::isfinite(amount_cv) && amount_cv >= irregular_cv;
  if (timing || amounts) return Verdict::agree;
  return std::isfinite(interval_cv) || std::isfinite(amount_cv) ? Verdict::disagree
                                                                : Verdict::undetermined;
}

bool clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                       double ratio_lognormal, double p_lognormal) {
  const auto beats = [](double ratio, double p) {
    return std::isfinite(ratio) && ratio > 0 && std::isfinite(p) && p < power_law_p_threshold;
  };
  return std::isfinite(gof_p) && gof_p >= power_law_p_threshold &&
         beats(ratio_exponential, p_exponential) && beats(ratio_lognormal, p_lognormal);
}

}  // namespace sandpile::reproduce
