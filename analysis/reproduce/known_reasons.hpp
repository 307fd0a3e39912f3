// What the project has found about why a row disagrees with the paper beyond what the row's own
// numbers say: measured in other studies or at other model versions, so not computable from the
// report's store. Keyed on the row's quantity; empty when nothing is known.
#pragma once

#include <string>
#include <string_view>

#include "analysis/reproduce/figure_registry.hpp"

namespace sandpile::reproduce {

std::string known_reason(Variant variant, std::string_view quantity);

}  // namespace sandpile::reproduce
