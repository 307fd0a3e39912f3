// The exponent a pure power-law fit reports on a distribution with a cutoff: the limit of the
// discrete maximum-likelihood α (power_law_fit.hpp) on infinitely many values from
// P(s) ∝ s^−τ·e^{−s/s_c}, fitted from xmin. The likelihood equation sets the fitted law's mean of
// ln s equal to the data's, so the limit is the α whose power law from xmin has the model's mean
// ln s. It is what a finite system's cutoff does to a fitted exponent, and, with s_c from the
// finite-size scaling, what the same fit would give on a system of another size.
#pragma once

#include <cstdint>

namespace sandpile::analysis {

// rate = 1/s_c (0: no cutoff, the answer is tau for tau > 1). NaN when the root is not bracketed.
double effective_exponent(double tau, double rate, std::int64_t xmin);

}  // namespace sandpile::analysis
