// Whether one of our numbers agrees with the paper's. The paper prints bare values ("≈ 21°",
// "m ≈ −1.4") without errors, so a printed value is taken to carry half a unit of its last digit
// (δ); ours carries its standard error σ. Agreement is |ours − paper| ≤ 2·√(σ² + δ²). Qualitative
// claims ("decreases", "independent of N", "largest at S_m") are tested on 95 % intervals, and
// every test has three answers: reproduced, not reproduced, and undetermined when the interval
// is too wide to tell the claim from its opposite. An interval that merely contains the claimed
// value does not reproduce it.
#pragma once

#include <string_view>

#include "analysis/linear_fit.hpp"

namespace sandpile::reproduce {

// Besides the three answers of a test, two rows that are no test of the paper's physics: an
// erratum (a printed formula that contradicts the paper's own text, SPEC 8, listed apart and not
// counted as not reproduced) and a number that is not meaningful (the slope of a line the same
// data reject: it changes with the points fitted, and no number of seeds makes it a measurement).
enum class Verdict { agree, disagree, undetermined, erratum, not_meaningful };
// The table cells: "reproduced", "**not reproduced**", "undetermined", "erratum",
// "not meaningful".
std::string_view verdict_text(Verdict verdict);

inline constexpr double agreement_sigmas = 2.0;

// The smallest difference of slope the paper could have seen: it prints slopes to the degree
// ("≈ 21°" at N = 300 and at N = 1100). A qualitative claim about slopes is decided against a
// difference of this size, not against exactly zero.
inline constexpr double slope_resolution_deg = 1.0;

// (ours − paper)/√(σ² + δ²); NaN when ours or σ is not finite.
double deviation_in_sigmas(double ours, double sigma, double paper, double paper_half_digit);
// Not reproduced when the deviation exceeds agreement_sigmas, however wide σ; reproduced when
// within it, unless σ is so large that agreement would say little (agreement_sigmas·σ above
// decisive_fraction of |paper|: undetermined); undetermined when ours or σ is not finite (σ = 0
// is allowed: δ alone then sets the scale). 30 % is the precision the issue asks of
// the shape slope (a ≈ 130 within ±40); a slope of 21° is then decided with σ up to 3.2°, an
// exponent of −1.4 with σ up to 0.21. Wider errors would let almost any value "agree".
inline constexpr double decisive_fraction = 0.3;
Verdict compare_value(double ours, double sigma, double paper, double paper_half_digit);

// "Independent of N", "the same at both sizes": an equivalence test. Reproduced when the whole
// 95 % interval lies within ±margin (any effect is too small to matter), not reproduced when it
// lies wholly outside (there is an effect larger than the margin), undetermined otherwise: an
// interval of [−0.24, +1.22]°/grain contains 0 but also trends a hundred times the margin.
Verdict negligible(analysis::Interval ci95, double margin);
// "Decreases": reproduced when the whole 95 % interval lies below 0, not reproduced when it
// lies above −margin (a decrease, if any, smaller than the margin, or an increase),
// undetermined otherwise.
Verdict decreases(analysis::Interval ci95, double margin);

// "Larger than": d = larger − smaller with standard error σ. Reproduced when d > 2σ, not
// reproduced when d + 2σ < margin (the difference is below the margin at 95 %), undetermined
// otherwise. With margin 0, not reproduced means significantly smaller.
Verdict exceeds(double larger, double smaller, double sigma, double margin = 0.0);

// "Larger than" on a Student-t interval of the difference (paired, or from few seeds):
// reproduced when the whole 95 % interval lies above 0, not reproduced when it lies below
// margin, undetermined otherwise. The t-interval form of `exceeds`.
Verdict exceeds_interval(analysis::Interval ci95, double margin);

// The interval value ± 1.96·σ (NaN bounds for a NaN input).
analysis::Interval interval95(double value, double sigma);

// The distance a 95 % interval centred on `value` must still travel before `negligible` decides:
// to lie within ±margin (margin − |value|) or wholly outside it (|value| − margin), whichever
// side value is on. What the seeds-to-decide estimate of an undetermined row starts from.
double distance_to_decide_negligible(double value, double margin);
// The same for `exceeds`-like rows decided against 0 on one side and margin on the other: the
// distance from d to the nearer of the two boundaries it is heading for (d > margin/2: 0 to clear
// upwards; else margin to clear downwards).
double distance_to_decide_exceeds(double d, double margin);

// "Most of them": reproduced when the 95 % Wilson interval of hits/total lies above 1/2, not
// reproduced when below, undetermined otherwise and for fewer than min_majority_total.
inline constexpr int min_majority_total = 10;
Verdict majority(int hits, int total);

// "Fluctuates irregularly": the mass is lost at irregular times or in irregular amounts. A
// coefficient of variation (sd/mean) is 0 for a regular signal and 1 for a Poisson process;
// irregular means ≥ 0.5 for the intervals between drops that lose mass or for the mass they
// lose. In a steady heap on a small platform almost every drop loses a grain, so the intervals
// alone would call a heap that sheds avalanches of all sizes "regular". Fewer than 3 losing
// drops: undetermined.
inline constexpr double irregular_cv = 0.5;
Verdict irregular_losses(double interval_cv, double amount_cv, int losing_drops);

// Power-law tails (Fig. 7, 8). A fit with fewer than min_tail values above x_min decides
// nothing: the goodness-of-fit test has no power and x_min itself is noise.
inline constexpr double power_law_p_threshold = 0.1;
inline constexpr int min_tail = 50;
// "Might follow a power law": reproduced when the test does not reject it (p ≥ 0.1, CSN's
// threshold), not reproduced when it does, undetermined for a short tail or NaN.
Verdict power_law_not_rejected(double gof_p, int n_tail);
// "Clearly a power law": the test does not reject it and it beats both rivals significantly
// (Vuong R > 0 with p < 0.1).
bool clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                       double ratio_lognormal, double p_lognormal);
// "Not clearly a power law" (Fig. 8): not reproduced when clearly one; reproduced when the test
// rejects it, a rival is significantly better, or a tail of at least min_tail values could not
// single it out; undetermined for a shorter tail that decided nothing.
Verdict not_clearly_power_law(double gof_p, double ratio_exponential, double p_exponential,
                              double ratio_lognormal, double p_lognormal, int n_tail);

}  // namespace sandpile::reproduce
