// The reasons found elsewhere are keyed on the rows' names (row_names.hpp, which the figures
// use too): each is found at the paper's sizes, and stays out of the variants whose piles it
// does not describe.
#include <gtest/gtest.h>

#include "analysis/reproduce/known_reasons.hpp"
#include "analysis/reproduce/row_names.hpp"

namespace sandpile::reproduce {
namespace {

TEST(KnownReasons, MatchTheCompositeRowsAtThePapersSizesOnly) {
  for (Variant v : {Variant::medium, Variant::full}) {
    const PileSizes sizes = pile_sizes(v);
    for (int n : {sizes.composite_small, sizes.composite_large})
      EXPECT_FALSE(known_reason(v, row_name::composite_slope(n)).empty()) << n;
  }
  for (Variant v : {Variant::quick, Variant::ci}) {
    const PileSizes sizes = pile_sizes(v);
    EXPECT_TRUE(known_reason(v, row_name::composite_slope(sizes.composite_large)).empty());
    EXPECT_TRUE(known_reason(v, row_name::mean_over_shapes).empty());
  }
  // What the medium variant's own piles and platform showed stays in its report.
  for (std::string_view row :
       {row_name::mean_over_shapes, row_name::shape_slope_both, row_name::line_fits_both,
        row_name::between_round_and_peak, row_name::sizes_power_law, row_name::size_exponent,
        row_name::size_exponent_log_log}) {
    EXPECT_FALSE(known_reason(Variant::medium, row).empty()) << row;
    EXPECT_TRUE(known_reason(Variant::full, row).empty()) << row;
  }
}

}  // namespace
}  // namespace sandpile::reproduce
