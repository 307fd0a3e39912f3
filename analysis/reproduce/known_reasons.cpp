#include "analysis/reproduce/known_reasons.hpp"

#include "analysis/reproduce/row_names.hpp"

namespace sandpile::reproduce {

std::string known_reason(Variant variant, std::string_view quantity) {
  const bool paper_sizes = variant == Variant::medium || variant == Variant::full;
  if (!paper_sizes) return "";
  if (quantity == row_name::composite_slope(300))
    return "the smaller pile is steeper by a size effect of the pile itself, not of sleeping or "
           "the integrator (the Φ(N = 300) − Φ(N = 1100) row; studies/paper/README.md, \"Why the "
           "300-grain piles are steeper\")";
  if (quantity == row_name::composite_slope(1100))
    return "not known. Gear-6 piles of 1100 grains at model version 8 gave 21.2 ± 0.4° over "
           "three seeds, but 21.96° with a spread of 1.56° over four; whether the medium "
           "variant's Verlet step at t_c/10 raises Φ is within that spread and undetermined "
           "(studies/paper/README.md, \"The medium variant\")";
  // What follows was found on the medium variant's own piles and platform.
  if (variant != Variant::medium) return "";
  if (quantity == row_name::shape_slope_both || quantity == row_name::line_fits_both)
    return "the points do not lie on one line: Φ rises with S up to L/r = 4 and then levels off "
           "at 24–26°, and the two branches agree where their S is alike (L/r = 4 and 12, 2 and "
           "16), so Φ looks like a function of S, but not a linear one; a line's slope then "
           "depends on which shapes it spans, and its interval widens by √(χ²/dof)";
  if (quantity == row_name::between_round_and_peak)
    return "the round grains are compared at the same pile size, where they are still steep: "
           "they flatten as the pile grows (Fig. 3), and the paper's round piles were larger";
  if (quantity == row_name::size_exponent || quantity == row_name::size_exponent_log_log)
    return "not known. The paper's own method on our sizes gives the same as the maximum "
           "likelihood, so the method is not the reason; our platform is 240 mm against 820 mm, "
           "its heap a tenth of the paper's, and a smaller heap ends the distribution at smaller "
           "avalanches";
  if (quantity == row_name::sizes_power_law)
    return "a log-normal describes the sizes better than the power law (the Vuong test of Fig. "
           "7); a heap of a few hundred grains bends the distribution off at avalanches of a "
           "hundred grains or so, which a power law cannot follow";
  if (quantity == row_name::mean_over_shapes)
    return "Fig. 11's piles hold 200 grains, in the steep range of Fig. 3 (Φ(200) of L/r = 4 "
           "is about 3° above Φ(1100)), which lifts every shape alike and leaves the slope a "
           "of Φ against S as it is";
  return "";
}

}  // namespace sandpile::reproduce
