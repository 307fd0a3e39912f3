// Whether one of our numbers agrees with the paper's. The paper prints bare values ("≈ 21°",
// "m ≈ −1.4") without errors, so a printed value is taken to carry half a unit of its last digit
// (δ); ours carries its standard error σ. Agreement is |ours − paper| ≤ 2·√(σ² + δ²). Qualitative
// claims ("decreases", "independent of N") are tested on 95 % intervals instead.
#pragma once

#include <string_view>

#include "analysis/linear_fit.hpp"

namespace sandpile::reproduce {

enum class Verdict { agree, disagree, undetermined };
std::string_view verdict_text(Verdict verdict);  // "yes", "**no**", "n/a"

inline constexpr double agreement_sigmas = 2.0;

// (ours − paper)/√(σ² + δ²); NaN when ours or σ is not finite.
double deviation_in_sigmas(double ours, double sigma, double paper, double paper_half_digit);
// Within agreement_sigmas of the deviation; undetermined when ours or σ is not finite (σ = 0 is
// allowed: δ alone then sets the scale), and when σ is so large that the test says nothing
// (agreement_sigmas·σ ≥ |paper|: ours could not tell the paper's value from 0).
Verdict compare_value(double ours, double sigma, double paper, double paper_half_digit);

// "Independent of N": the 95 % interval of the trend contains 0. Undetermined for a NaN interval.
Verdict interval_contains(analysis::Interval ci95, double value);
// "Decreases": the whole 95 % interval lies below 0.
Verdict interval_below(analysis::Interval ci95, double value);

// "Larger than": larger − smaller > agreement_sigmas·σ, σ the error of the difference.
Verdict exceeds(double larger, double smaller, double sigma);

// "Fluctuates irregularly": the mass is lost at irregular times or in irregular amounts. A
// coefficient of variation (sd/mean) is 0 for a regular signal and 1 for a Poisson process;
// irregular means ≥ 0.5 for the intervals between drops that lose mass or for the mass they
// lose. In a steady heap on a small platform almost every drop loses a grain, so the intervals
// alone would call a heap that sheds avalanches of all sizes "regular". Fewer than 3 losing
// drops: undetermined.
inline constexpr double irregular_cv = 0.5;
Verdict irregular_losses(double interval_cv, double amount_cv, int losing_drops);

// "Not clearly a power law" (Fig. 8): it is, clearly, only when the goodness-of-fit test does
// not reject it (p ≥ 0.1, CSN's threshold) and it beats both rivals significantly (Vuong R > 0
// with p < 0.1). Undetermined for NaN inputs.
inline constexpr double power_law_p_threshold = 0.1;
bool clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                       double ratio_lognormal, double p_lognormal);

}  // namespace sandpile::reproduce
