#include "analysis/reproduce/known_reasons.hpp"

namespace sandpile::reproduce {

std::string known_reason(Variant variant, std::string_view quantity) {
  const bool paper_sizes = variant == Variant::medium || variant == Variant::full;
  if (!paper_sizes) return "";
  if (quantity == "Φ, composite grains L/r = 4, N = 300")
    return "the smaller pile is steeper by a size effect of the pile itself, not of sleeping or "
           "the integrator (the Φ(N = 300) − Φ(N = 1100) row; studies/paper/README.md, \"Why the "
           "300-grain piles are steeper\")";
  if (quantity == "Φ, composite grains L/r = 4, N = 1100")
    return "not known. Gear-6 piles of 1100 grains at model version 8 gave 21.2 ± 0.4° over "
           "three seeds, but 21.96° with a spread of 1.56° over four; whether the medium "
           "variant's Verlet step at t_c/10 raises Φ is within that spread and undetermined "
           "(studies/paper/README.md, \"The medium variant\")";
  if (variant == Variant::medium && quantity == "mean slope over shapes")
    return "Fig. 11's piles hold 200 grains, in the steep range of Fig. 3 (Φ(200) of L/r = 4 "
           "is about 3° above Φ(1100)), which lifts every shape alike and leaves the slope a "
           "of Φ against S as it is";
  return "";
}

}  // namespace sandpile::reproduce
