// Measurements per drop (SPEC 5): slopes of synthetic heaps of known angle, mass and centre
// of mass, the avalanche count, and removal at the edge of a finite platform.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/measure/drop_measurement.hpp"
#include "engine/state/grain_builder.hpp"
#include "engine/state/snapshot_of.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

constexpr double deg = M_PI / 180;

// A heap of disks of radius r on a square lattice, filling the region under
// y = base + H − tan(θ_side)·|x| above a flat platform of radius-r_p disks.
World triangle_heap(double left_deg, double right_deg, double half_base_m, double r) {
  World w;
  PlatformParams p;
  p.finite = true;
  p.length_m = 4 * half_base_m;
  p.mean_radius_m = 1e-3;
  p.relative_spread = 0;
  w.platform.emplace(p, 0.0, Rng(1, RngStream::platform));
  const double base = 1e-3;  // mean platform top
  const double height = half_base_m * std::tan(right_deg * deg);
  const double left_base = height / std::tan(left_deg * deg);
  for (double y = base + r; y < base + height; y += 2 * r)
    for (double x = -left_base; x <= half_base_m; x += 2 * r) {
      const double t = x < 0 ? std::tan(left_deg * deg) : std::tan(right_deg * deg);
      if (y + r <= base + height - t * std::abs(x) + r) add_round_grain(w, {x, y}, r, 2.65);
    }
  return w;
}

MeasureParams defaults() {
  return MeasureParams{};
}

class TriangleHeap : public ::testing::TestWithParam<double> {};

// Measured: Eq. 13 reads 0.1–0.5° high (the toe's lattice steps), the flank fit within 0.1°.
TEST_P(TriangleHeap, BothEstimatorsGiveTheAngleWithinHalfADegree) {
  const double angle = GetParam();
  const auto w = triangle_heap(angle, angle, 0.08, 0.4e-3);
  const auto profile = surface_profile(w, 0.0, 0.4e-3);
  const auto slope = pile_slope(w, profile, defaults());
  ASSERT_GT(w.disks.size(), 1000);
  EXPECT_NEAR(slope.left.eq13_deg, angle, 0.5);
  EXPECT_NEAR(slope.right.eq13_deg, angle, 0.5);
  EXPECT_NEAR(slope.left.fit_deg, angle, 0.5);
  EXPECT_NEAR(slope.right.fit_deg, angle, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Angles, TriangleHeap, ::testing::Values(15.0, 21.0, 30.0));

TEST(TriangleHeap, AsymmetricHeapGivesTheRightLeftAndRightValues) {
  const auto w = triangle_heap(15, 30, 0.06, 0.4e-3);
  const auto profile = surface_profile(w, 0.0, 0.4e-3);
  const auto slope = pile_slope(w, profile, defaults());
  EXPECT_NEAR(slope.left.eq13_deg, 15, 0.5);
  EXPECT_NEAR(slope.right.eq13_deg, 30, 0.5);
  EXPECT_NEAR(slope.left.fit_deg, 15, 0.5);
  EXPECT_NEAR(slope.right.fit_deg, 30, 0.5);
}

// The analysis reads stored piles (analysis/flank_profile.hpp): their profile must be the one
// the engine measured on the live world, bit for bit.
TEST(TriangleHeap, AStoredPileHasTheProfileOfItsWorld) {
  const auto w = triangle_heap(17, 28, 0.05, 0.4e-3);
  const auto live = surface_profile(w, 0.0, 0.7e-3);
  const auto stored = surface_profile(snapshot_of(w, nullptr, 1), 0.7e-3);
  ASSERT_GT(live.right_m.size(), 50u);
  EXPECT_EQ(stored.base_y_m, live.base_y_m);
  EXPECT_EQ(stored.right_m, live.right_m);
  EXPECT_EQ(stored.left_m, live.left_m);
}

TEST(HeapMass, MassAndCentreOfKnownDisks) {
  World w;
  add_round_grain(w, {0.01, 0.002}, 1e-3, 2.65);
  add_round_grain(w, {-0.02, 0.004}, 2e-3, 2.65);
  const double m1 = disk_mass(1e-3, 2.65), m2 = disk_mass(2e-3, 2.65);
  const auto h = heap_mass(w, 0.005, 0.001);
  EXPECT_NEAR(h.mass_kg, m1 + m2, 1e-18);
  EXPECT_NEAR(h.centre_m.x(), (m1 * 0.005 + m2 * -0.025) / (m1 + m2), 1e-15);
  EXPECT_NEAR(h.centre_m.y(), (m1 * 0.001 + m2 * 0.003) / (m1 + m2), 1e-15);
}

TEST(Avalanche, CountsGrainsDisplacedBeyondTheThresholdExceptTheNewOne) {
  World w;
  for (int k = 0; k < 5; ++k) add_round_grain(w, {0.01 * k, 0.001}, 1e-3, 2.65);
  const auto before = centres_by_id(w);
  add_round_grain(w, {0.3, 0.3}, 1e-3, 2.65);  // the new grain: never counted
  const double threshold = 0.75e-3;
  w.disks.position(0, 1) += 0.8e-3;  // moved: counts
  w.disks.position(1, 2) -= 2e-3;    // moved: counts
  w.disks.position(0, 3) += 0.7e-3;  // below the threshold
  w.disks.position(0, 5) += 5e-3;    // the new grain moving
  EXPECT_EQ(count_displaced(before, w, threshold, w.grains.back().id), 2);
  // A grain that left the system has moved too.
  std::vector<bool> gone(static_cast<std::size_t>(w.grain_count()), false);
  gone[4] = true;
  w.remove_grains(gone);
  EXPECT_EQ(count_displaced(before, w, threshold, w.grains.back().id), 3);
}

TEST(EdgeRemoval, AGrainFallingOffAFinitePlatformIsRemovedAndCountedOnce) {
  auto c = test::disk_scene(effect_gravity | effect_friction | effect_platform | effect_removal);
  PlatformParams& platform = params_of<PlatformContact>(c);
  platform.finite = true;
  platform.length_m = 6e-3;  // a single platform disk
  platform.relative_spread = 0;
  c.drop.grains = 3;
  c.drop.offset_m = 1e-3;  // off the crest: every grain rolls off
  c.drop.max_time_s = 0.5;
  auto run = make_runner(c);
  ASSERT_EQ(run->world().platform->size(), 1u);
  std::int64_t lost = 0;
  for (int k = 0; k < 3; ++k) {
    const auto grains_before = run->world().grain_count();
    const auto ev = run->drop_one();
    EXPECT_EQ(ev.grains_lost, 1) << "drop " << k;
    EXPECT_EQ(ev.new_grain, -1);
    EXPECT_GT(ev.mass_lost_kg, 0.0);
    EXPECT_EQ(run->world().grain_count(), grains_before);
    lost += ev.grains_lost;
  }
  EXPECT_EQ(lost, 3);
}

}  // namespace
}  // namespace sandpile
