// The one drop loop: it makes the drops it is asked for, hands on the same records a drop and
// its measurement give by hand, and stops between drops when asked to.
#include <gtest/gtest.h>

#include <vector>

#include "engine/measure/grow_pile.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

SceneConfig small_pile() {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.run_until_s.reset();
  c.drop.grains = 4;
  c.seed = 3;
  return c;
}

TEST(GrowPile, HandsOnTheRecordsOfDropAndMeasureByHandInOrder) {
  const auto c = small_pile();
  auto by_hand = make_runner(c);
  DropMeasurement hand_measure(c);
  std::vector<DropRecord> expected;
  for (int k = 0; k < 3; ++k) {
    hand_measure.begin_event(by_hand->world());
    expected.push_back(hand_measure.end_event(by_hand->world(), by_hand->drop_one()));
  }

  auto grown = make_runner(c);
  DropMeasurement measure(c);
  std::vector<DropRecord> records;
  const auto made = grow_pile(*grown, measure, {3, {}}, [&](const GrownDrop& d) {
    EXPECT_EQ(d.event.drop, d.record.drop);
    EXPECT_GE(d.engine_s, d.event.wall_s);  // the drop and its measurement
    records.push_back(d.record);
  });
  EXPECT_EQ(made, 3);
  EXPECT_EQ(grown->drops_done(), 3);
  ASSERT_EQ(records.size(), expected.size());
  for (std::size_t k = 0; k < records.size(); ++k) {
    EXPECT_EQ(records[k].drop, static_cast<std::int64_t>(k + 1));
    EXPECT_EQ(records[k].steps, expected[k].steps);
    EXPECT_EQ(records[k].slope_deg, expected[k].slope_deg);
    EXPECT_EQ(records[k].com_x_m, expected[k].com_x_m);
    EXPECT_EQ(records[k].avalanche_size, expected[k].avalanche_size);
    EXPECT_EQ(records[k].d_slope_deg, expected[k].d_slope_deg);
  }
}

TEST(GrowPile, AStopRequestIsHonouredBetweenDrops) {
  const auto c = small_pile();
  auto runner = make_runner(c);
  DropMeasurement measure(c);
  int polls = 0, handed_on = 0;
  const GrowLimits limits{4, [&] { return ++polls > 2; }};
  const auto made = grow_pile(*runner, measure, limits, [&](const GrownDrop&) { ++handed_on; });
  EXPECT_EQ(made, 2);
  EXPECT_EQ(handed_on, 2);
  EXPECT_EQ(runner->drops_done(), 2);

  const auto none = grow_pile(*runner, measure, {4, [] { return true; }}, [](const GrownDrop&) {
    ADD_FAILURE() << "no drop after a stop request";
  });
  EXPECT_EQ(none, 0);
  EXPECT_EQ(runner->drops_done(), 2);
}

}  // namespace
}  // namespace sandpile
