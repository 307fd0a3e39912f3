// How many seeds would decide an undetermined row, from the spread measured so far: the
// smallest number of piles for which a test at 95 % would come out decided with 80 % power if
// the true value were the one measured. An undetermined row then says what it would take
// instead of only that it could not tell.
#pragma once

#include <cstddef>
#include <optional>

namespace sandpile::analysis {

inline constexpr double decision_power = 0.8;
// Beyond this the answer is "more than max_seeds": the measured value sits so close to the
// boundary that no affordable ensemble decides it.
inline constexpr std::size_t max_seeds = 1000;

// A paired (or one-sample) t interval of n values with spread sd: the smallest n ≥ 2 with
// δ·√n/sd ≥ t_0.975(n − 1) + t_0.8(n − 1), δ the distance from the measured value to the
// boundary the interval must clear (for an equivalence test, the margin minus |difference|).
// None when δ ≤ 0 or sd is not finite, or above max_seeds.
std::optional<std::size_t> pairs_to_decide(double delta, double sd);

// Two independent ensembles of n seeds each, spreads sd_a and sd_b: the same on 2(n − 1)
// degrees of freedom with the spread √(sd_a² + sd_b²).
std::optional<std::size_t> seeds_each_to_decide(double delta, double sd_a, double sd_b);

// The lack-of-fit F test of a line through c groups of n seeds each (lack_of_fit.hpp): the
// smallest seeds per group at which it rejects at level alpha with 80 % power, if the groups'
// means lie off the line as measured. The noncentrality grows with the seeds, λ(k) = λ̂·k/n with
// λ̂ = (c − 2)(F − 1) from the measured F; the noncentral F by Patnaik's approximation
// ((d1 + λ)/d1 times a central F on (d1 + λ)²/(d1 + 2λ) and d2). None when F ≤ 1 (no lack of
// fit to find) or above max_seeds.
std::optional<std::size_t> seeds_to_reject_line(double f_statistic, std::size_t groups,
                                                std::size_t seeds_per_group, double alpha);
// The power of that test at noncentrality lambda, degrees of freedom d1, d2, level alpha.
double lack_of_fit_power(double lambda, double d1, double d2, double alpha);

}  // namespace sandpile::analysis
