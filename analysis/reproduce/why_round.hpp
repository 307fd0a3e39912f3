// Issue #34, item 4: round grains with friction at the paper's size, N = 1800
// (studies/paper/why/round_1800.toml), at the step of friction revision 2 (the spin of a disk
// against six contacts; studies/paper/why/README.md). Per pile and window of drops: Φ and how
// many of the drops ran to the time cap, so that no Φ is read without the share of piles that
// were not at rest; across piles, Φ of the last window with its Student-t interval.
#pragma once

#include "analysis/reproduce/follow_up_registry.hpp"

namespace sandpile::reproduce {

FollowUpSection reproduce_why_round(const FollowUpContext& ctx, const FollowUpStudy& study);

}  // namespace sandpile::reproduce
