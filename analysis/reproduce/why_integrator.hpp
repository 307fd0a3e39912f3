// Issue #34, item 1: does the integrator change the 1100-grain pile? Gear-6 at its default step
// against velocity Verlet at t_c/10 on the same seeds (studies/paper/why/integrator_1100.toml),
// compared pile by pile: Φ over the second half of the drops, the flank fit, mean N_A, the rate
// of avalanches of at least a tenth of the pile, and the two size distributions (KS). The piles
// of one seed start from the same drops, so the differences are paired; the decision is the
// equivalence test at ±1° on Φ (agreement.hpp), or the pairs it would take at 80 % power.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/few_seeds.hpp"
#include "analysis/reproduce/follow_up_registry.hpp"

namespace sandpile::reproduce {

// The decision on Φ from the paired differences done so far: undetermined while fewer pairs
// than planned are done (the study was sized for the planned number, and stopping at the first
// pleasing answer would bias it), else negligible(ci95, ±1°).
struct IntegratorDecision {
  Verdict verdict = Verdict::undetermined;
  std::string text;  // "undetermined (3 of 8 pairs done)", "the integrators agree within ±1°", …
  std::optional<std::size_t> pairs_needed;  // at 80 % power, from the spread measured
  bool from_one_side = false;  // pairs_needed estimated from one integrator's spread alone
};
IntegratorDecision decide_integrator(const std::optional<analysis::PairedDifference>& phi,
                                     std::size_t pairs_done, std::size_t pairs_planned,
                                     double one_side_sd);

FollowUpSection reproduce_why_integrator(const FollowUpContext& ctx, const FollowUpStudy& study);

}  // namespace sandpile::reproduce
