// The flank stretch by stretch: a heap with a kink in its flank shows the two angles in the
// right stretches, and the bin width read off a stored pile is the engine's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "analysis/flank_profile.hpp"
#include "engine/state/grain_builder.hpp"
#include "engine/state/snapshot_of.hpp"

namespace sandpile::analysis {
namespace {

constexpr double deg = M_PI / 180;

// h(x) of a flank at `inner_deg` from the axis to the kink at half the half-base, then at
// `outer_deg` to the toe, on both sides; the profile's bins hold h at their centres.
SurfaceProfile kinked(double inner_deg, double outer_deg, double half_base_m, double bin_m) {
  SurfaceProfile p;
  p.bin_width_m = bin_m;
  const double kink = half_base_m / 2;
  const double height =
      kink * std::tan(inner_deg * deg) + (half_base_m - kink) * std::tan(outer_deg * deg);
  for (double x = 0.5 * bin_m; x < half_base_m; x += bin_m) {
    const double drop =
        x < kink ? x * std::tan(inner_deg * deg)
                 : kink * std::tan(inner_deg * deg) + (x - kink) * std::tan(outer_deg * deg);
    p.right_m.push_back(height - drop);
  }
  p.left_m = p.right_m;
  p.right_m.push_back(0), p.left_m.push_back(0);  // the end of the heap
  return p;
}

TEST(FlankPieces, AKinkedFlankShowsBothAnglesInTheirStretches) {
  const auto p = kinked(32, 18, 0.2, 1.5e-3);
  const std::array<double, 5> edges{0.0, 0.25, 0.5, 0.75, 1.0};
  const auto pieces = flank_pieces(p, edges);
  ASSERT_EQ(pieces.right_deg.size(), 4u);
  for (const auto* side : {&pieces.left_deg, &pieces.right_deg}) {
    EXPECT_NEAR((*side)[0], 32, 0.1);
    EXPECT_NEAR((*side)[1], 32, 0.5);  // its last bin may straddle the kink
    EXPECT_NEAR((*side)[2], 18, 0.5);
    EXPECT_NEAR((*side)[3], 18, 0.1);
  }
}

TEST(FlankPieces, AStraightFlankHasOneAngleEverywhereAndTooShortAStretchIsNaN) {
  const auto p = kinked(21, 21, 0.1, 1e-3);
  const std::array<double, 4> edges{0.0, 0.5, 0.51, 1.0};
  const auto pieces = flank_pieces(p, edges);
  EXPECT_NEAR(pieces.right_deg[0], 21, 1e-9);
  EXPECT_TRUE(std::isnan(pieces.right_deg[1]));  // one bin wide
  EXPECT_NEAR(pieces.right_deg[2], 21, 1e-9);
}

TEST(MeasurementBinWidth, IsHalfTheSideOfCompositeGrainsAndTheRadiusOfRoundOnes) {
  World composite;
  for (int k = 0; k < 3; ++k) {
    CompositeGrainSpec g;
    g.centre = {0.01 * k, 0.01};
    g.side_m = 3e-3 * (1 + 0.1 * k);
    g.corner_radius_m = g.side_m / 4;
    g.angle_rad = 0.3 * k;
    add_composite_grain(composite, g, 2.65);
  }
  EXPECT_NEAR(measurement_bin_width(snapshot_of(composite, nullptr, 3)), 0.5 * 3.3e-3, 1e-15);
  World round;
  add_round_grain(round, {0, 0}, 1e-3, 2.65);
  add_round_grain(round, {0.01, 0}, 2e-3, 2.65);
  EXPECT_NEAR(measurement_bin_width(snapshot_of(round, nullptr, 2)), 1.5e-3, 1e-15);
  EXPECT_TRUE(std::isnan(measurement_bin_width(snapshot_of(World{}, nullptr, 0))));
}

}  // namespace
}  // namespace sandpile::analysis
