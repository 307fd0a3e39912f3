#include "analysis/effective_exponent.hpp"

#include <cmath>

#include "analysis/hurwitz_zeta.hpp"
#include "analysis/power_law_cutoff.hpp"

namespace sandpile::analysis {

double effective_exponent(double tau, double rate, std::int64_t xmin) {
  const double target = cutoff_mean_log(tau, rate, xmin);
  const double q = static_cast<double>(xmin);
  // E[ln X] of the power law from xmin is −∂ln ζ/∂α, falling from ∞ (α → 1) to ln xmin (α → ∞).
  auto mean_log = [&](double a) { return -log_hurwitz_zeta_derivatives(a, q).d1; };
  double low = 1.0 + 1e-9, high = 60.0;
  if (!std::isfinite(target) || mean_log(low) < target || mean_log(high) > target) return NAN;
  for (int i = 0; i < 200 && high - low > 1e-12; ++i) {
    const double mid = 0.5 * (low + high);
    (mean_log(mid) > target ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace sandpile::analysis
