// Why a smaller pile of the same grains is steeper (the medium variant's Φ(300) against
// Φ(1100), issue #24): the flank of the stored piles stretch by stretch, and the slope and the
// large avalanches of the growing piles window by window.
#pragma once

#include <string>

#include "analysis/reproduce/report_parts.hpp"

namespace sandpile::reproduce {

struct SizeEffect {
  std::string markdown;  // a subsection of Fig. 3, tables included
  std::string why;       // what the tables say about the difference, for the summary row
};

// The largest of 1, 2, 5, 10, 20, 25, 50, 100, 200, 500 grains not above a tenth of the pile:
// windows and the "large avalanche" threshold scale with the pile and stay round numbers.
int tenth_of(std::int64_t grains);

// runs: the done runs of Fig. 3; small and large: the two composite pile sizes compared.
SizeEffect pile_size_effect(const ReproduceContext& ctx,
                            const std::vector<analysis::db::RunRow>& runs, int small, int large);

}  // namespace sandpile::reproduce
