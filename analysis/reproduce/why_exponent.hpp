// Issue #34, item 3: the avalanche exponent's finite size. The finite platform at several
// lengths P (studies/paper/why/platform_sizes.toml and platform_480.toml, one store; the 240 mm
// runs are the medium Fig. 7 runs, read by their ids whoever ran them). Per length: the
// maximum-likelihood power law of Fig. 7 and the same with an exponential cutoff. Across
// lengths: the moment analysis (finite_size_scaling.hpp) gives τ and the cutoff exponent D, the
// collapse figure draws them, and the cutoff amplitude s_c = A·P^D, fitted per length at the
// common τ, gives the exponent the fit of Fig. 7 would return at the paper's 820 mm
// (effective_exponent.hpp), against which the m row is judged beside the paper's −1.4.
#pragma once

#include "analysis/reproduce/follow_up_registry.hpp"

namespace sandpile::reproduce {

// The paper's platform (section 3.2) and its exponent, m ≈ −1.4 read to half a unit of the last
// digit.
inline constexpr double paper_platform_mm = 820.0;
inline constexpr double paper_size_exponent = -1.4, paper_size_exponent_half_digit = 0.05;

FollowUpSection reproduce_why_exponent(const FollowUpContext& ctx, const FollowUpStudy& study);

}  // namespace sandpile::reproduce
