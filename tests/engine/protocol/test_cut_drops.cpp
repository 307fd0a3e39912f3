// A drop cut short between two steps (Runner::cut_drops_on) and continued, in the same runner
// or from its checkpoint in a fresh one, ends with the bits of a drop never cut: the drop
// loop's state, the neighbour lists and the effects' drop state all travel in the checkpoint.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/protocol/simulation_state.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

struct Case {
  std::string name;
  SceneConfig scene;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  auto plain = test::composite_scene(effect_gravity | effect_platform);
  out.push_back({"composite gear6", plain});
  auto sleeping =
      test::composite_scene(effect_gravity | effect_platform | effect_sleeping, "verlet");
  // Grains that fall asleep and wake within the drops, a refresh, holds.
  params_of<Sleeping>(sleeping).sleep_speed_m_s = 2e-2;
  params_of<Sleeping>(sleeping).sleep_time_s = 1e-3;
  params_of<Sleeping>(sleeping).balance_fraction = 0.5;
  params_of<Sleeping>(sleeping).wake_all_every = 2;
  out.push_back({"composite verlet with sleeping", sleeping});
  auto friction = test::disk_scene(effect_gravity | effect_platform | effect_friction);
  out.push_back({"round with friction", friction});
  // Drops that settle with sleepers: the settle checks' wakes (balance, refresh) inside them.
  auto round_sleeping = friction;
  round_sleeping.effects |= effect_sleeping;
  params_of<Sleeping>(round_sleeping) = params_of<Sleeping>(sleeping);
  out.push_back({"round with friction and sleeping", round_sleeping});
  auto finite = test::composite_scene(effect_gravity | effect_platform | effect_removal);
  params_of<PlatformContact>(finite).finite = true;
  params_of<PlatformContact>(finite).length_m = 0.01;  // grains fall off its ends
  out.push_back({"finite platform with removal", finite});
  for (auto& c : out) {
    c.scene.seed = 3;
    c.scene.drop.grains = 4;
    c.scene.drop.height_m = 1e-3;
    c.scene.drop.max_time_s = 0.15;  // s: drops that settle, and some cut off by the cap
  }
  return out;
}

std::uint32_t tag_of(const std::vector<std::byte>& state) {
  std::uint32_t t = 0;
  std::memcpy(&t, state.data(), sizeof t);
  return t;
}

// Drops cut at every first poll of each call (a few steps in), so at every phase of their rest
// checks; every `restore_every`-th cut state is restored into a fresh runner, the others
// continue in the same one.
struct Cuts {
  std::vector<std::byte> end_state;
  std::vector<DropEvent> events;
  std::int64_t cuts = 0, restores = 0;
};

Cuts drops_cut_everywhere(const SceneConfig& c, int drops, std::int64_t restore_every) {
  Cuts out;
  auto run = make_runner(c);
  run->cut_drops_on([] { return true; });
  while (static_cast<int>(out.events.size()) < drops) {
    const DropEvent ev = run->drop_one();
    if (!ev.cut) {
      out.events.push_back(ev);
      continue;
    }
    EXPECT_TRUE(run->drop_under_way());
    if (++out.cuts % restore_every != 0) continue;
    ++out.restores;
    const auto state = run->checkpoint();
    EXPECT_EQ(tag_of(state), SimulationState::tag_in_drop);
    run = make_runner(c);
    run->restore(state);
    run->cut_drops_on([] { return true; });
    EXPECT_TRUE(run->drop_under_way());
    EXPECT_EQ(run->drops_done(), ev.drop);
  }
  run->cut_drops_on({});
  out.end_state = run->checkpoint();
  return out;
}

TEST(CutDrop, ACutDropContinuedFromItsCheckpointEndsWithTheBitsOfOneNeverCut) {
  // What the cases must go through inside their drops, for the test to mean anything.
  std::int64_t settled = 0, capped = 0, lost = 0, slept = 0;
  for (const auto& [name, scene] : cases()) {
    auto whole = make_runner(scene);
    std::vector<DropEvent> events;
    for (int k = 0; k < 4; ++k) events.push_back(whole->drop_one());
    const auto reference = whole->checkpoint();
    EXPECT_EQ(tag_of(reference), SimulationState::tag) << name;

    const Cuts cut = drops_cut_everywhere(scene, 4, 101);
    EXPECT_GT(cut.restores, 10) << name;
    ASSERT_EQ(cut.events.size(), events.size()) << name;
    for (std::size_t k = 0; k < events.size(); ++k) {
      const DropEvent &a = cut.events[k], &b = events[k];
      EXPECT_EQ(a.drop, b.drop) << name;
      EXPECT_EQ(a.settled, b.settled) << name;
      EXPECT_EQ(std::memcmp(&a.settle_time_s, &b.settle_time_s, sizeof(double)), 0) << name;
      EXPECT_EQ(a.steps, b.steps) << name << " drop " << a.drop;
      EXPECT_EQ(a.grains_lost, b.grains_lost) << name;
      EXPECT_EQ(a.new_grain, b.new_grain) << name;
      EXPECT_EQ(a.disk_steps, b.disk_steps) << name;
      settled += b.settled ? 1 : 0;
      capped += b.settled ? 0 : 1;
      lost += b.grains_lost;
    }
    // Fewer disks integrated than there are: some slept.
    const DropEvent& last = events.back();
    if (last.disk_steps < static_cast<double>(last.steps * whole->world().disks.size())) ++slept;
  }
  EXPECT_GT(settled, 0);
  EXPECT_GT(capped, 0);
  EXPECT_GT(lost, 0);
  EXPECT_EQ(slept, 2);
}

TEST(CutDrop, ACutDropContinuesInTheSameRunnerAsIfNeverCut) {
  const auto scene = cases()[1].scene;
  auto whole = make_runner(scene);
  const DropEvent uncut = whole->drop_one();
  auto run = make_runner(scene);
  run->cut_drops_on([] { return true; });
  const DropEvent first = run->drop_one();
  ASSERT_TRUE(first.cut);
  EXPECT_GT(first.steps, 0);
  EXPECT_LT(first.steps, uncut.steps);
  run->cut_drops_on({});
  const DropEvent rest = run->drop_one();
  EXPECT_FALSE(rest.cut);
  EXPECT_FALSE(run->drop_under_way());
  EXPECT_EQ(rest.drop, 1);
  EXPECT_EQ(rest.steps, uncut.steps);
  EXPECT_EQ(run->checkpoint(), whole->checkpoint());
}

TEST(CutDrop, AStateBetweenDropsRestoredOverOneInsideADropEndsThatDrop) {
  const auto scene = cases()[0].scene;
  auto run = make_runner(scene);
  run->drop_one();
  const auto between = run->checkpoint();
  run->cut_drops_on([] { return true; });
  ASSERT_TRUE(run->drop_one().cut);
  run->restore(between);
  EXPECT_FALSE(run->drop_under_way());
  EXPECT_EQ(run->drops_done(), 1);
  run->cut_drops_on({});
  EXPECT_EQ(run->drop_one().drop, 2);
}

}  // namespace
}  // namespace sandpile
