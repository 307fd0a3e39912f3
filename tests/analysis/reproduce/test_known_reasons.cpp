// The reasons found elsewhere are keyed on the rows' quantities: they must match the rows the
// figures write at the paper's sizes, and stay out of the small variants, whose piles they do
// not describe.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "analysis/reproduce/known_reasons.hpp"

namespace sandpile::reproduce {
namespace {

TEST(KnownReasons, MatchTheCompositeRowsAtThePapersSizesOnly) {
  for (Variant v : {Variant::medium, Variant::full}) {
    const PileSizes sizes = pile_sizes(v);
    for (int n : {sizes.composite_small, sizes.composite_large})
      EXPECT_FALSE(known_reason(v, fmt::format("Φ, composite grains L/r = 4, N = {}", n)).empty())
          << n;
  }
  for (Variant v : {Variant::quick, Variant::ci}) {
    const PileSizes sizes = pile_sizes(v);
    EXPECT_TRUE(
        known_reason(v, fmt::format("Φ, composite grains L/r = 4, N = {}", sizes.composite_large))
            .empty());
    EXPECT_TRUE(known_reason(v, "mean slope over shapes").empty());
  }
  // What the medium variant's own piles and platform showed stays in its report.
  for (const char* row :
       {"mean slope over shapes", "a in Φ = a·S + b, both branches",
        "Φ = a·S + b describes the points, both branches", "a power law describes the sizes",
        "avalanche-size exponent m, h(N_A) ~ N_A^m, maximum likelihood"}) {
    EXPECT_FALSE(known_reason(Variant::medium, row).empty()) << row;
    EXPECT_TRUE(known_reason(Variant::full, row).empty()) << row;
  }
}

}  // namespace
}  // namespace sandpile::reproduce
