// Sleeping's wake rules: the refresh that wakes the whole heap (wake_all_every, refresh_time)
// and the contact wake test (closing, leaving and sliding speeds, the load).
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/effects/disk_contact.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/effects/sleep_state.hpp"
#include "tests/engine/effects/wake_check.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

SceneConfig wake_pile(unsigned extra) {
  auto c = test::composite_scene(effect_gravity | effect_platform | extra);
  c.seed = 4;
  c.drop.grains = 12;
  return c;
}

// Wake speeds no impact reaches: each new grain comes to rest on a rigid heap whose sleepers
// never take up its weight. `wake_all_every` wakes the whole heap at the end of every n-th
// drop, which then falls asleep again after the sleep time (no refresh time).
SceneConfig rigid_pile(std::int64_t wake_all_every) {
  auto c = wake_pile(effect_sleeping);
  SleepParams& sleep = params_of<Sleeping>(c);
  sleep.wake_speed_m_s = sleep.leave_speed_m_s = sleep.slide_speed_m_s = 10;
  sleep.wake_all_every = wake_all_every;
  sleep.refresh_time_s = 0;
  return c;
}

std::int64_t count_true(const std::vector<bool>& v) {
  return std::count(v.begin(), v.end(), true);
}

// Woken, the heap passes on the loads its sleepers held: after the refreshed drops its grains
// are as near balance as those of a pile that never slept, where the rigid heap's are not.
TEST(WakeAll, ARefreshLetsTheHeapTakeUpTheLoadsItsSleepersHeld) {
  auto rigid = make_runner(rigid_pile(0));
  auto refreshed = make_runner(rigid_pile(1));
  SleepParams check;
  check.balance_fraction = 0.2;
  for (int k = 0; k < 12; ++k) {
    rigid->drop_one();
    const auto ev = refreshed->drop_one();
    ASSERT_TRUE(ev.settled);
    // The whole heap, integrated at least until it can fall asleep again.
    const auto& c = refreshed->config();
    EXPECT_GE(ev.disk_steps, 0.9 * params_of<Sleeping>(c).sleep_time_s / refreshed->dt() *
                                 refreshed->world().disks.size());
  }
  auto never_asleep = make_runner(wake_pile(0));
  for (int k = 0; k < 12; ++k) never_asleep->drop_one();
  // A settled drop leaves a few grains still creeping below v_rest, sleeping or not (4 of 12
  // without sleeping, 2 refreshed, 9 rigid).
  const auto unbalanced_free = count_true(test::woken_by_check(never_asleep->world(), check));
  EXPECT_GE(count_true(test::woken_by_check(rigid->world(), check)), unbalanced_free + 3);
  EXPECT_LE(count_true(test::woken_by_check(refreshed->world(), check)), unbalanced_free + 1);
}

// Every third drop only: the first two are those of a scene without the refresh, bit for bit,
// and the third costs the whole heap on top of what it would have cost.
TEST(WakeAll, OnlyEveryNthDropWakesTheHeap) {
  auto plain = make_runner(rigid_pile(0));
  auto third = make_runner(rigid_pile(3));
  for (int k = 1; k <= 2; ++k) {
    const auto a = plain->drop_one();
    const auto b = third->drop_one();
    EXPECT_EQ(a.disk_steps, b.disk_steps) << "drop " << k;
  }
  EXPECT_EQ(plain->world().disks.position, third->world().disks.position);
  const auto a = plain->drop_one();
  const auto b = third->drop_one();
  const auto& c = third->config();
  EXPECT_GT(b.disk_steps - a.disk_steps, 0.9 * params_of<Sleeping>(c).sleep_time_s / third->dt() *
                                             (third->world().disks.size() - 5));
}

// A refresh time keeps the whole heap awake for that long: the refreshed drop costs at least
// every disk for the refresh time on top of the drop without it, and ends with the heap asleep
// again. Before the refresh the two drops are the same, bit for bit.
TEST(WakeAll, ARefreshTimeKeepsTheWholeHeapAwakeThatLong) {
  auto brief = make_runner(rigid_pile(3));
  SceneConfig held_config = rigid_pile(3);
  params_of<Sleeping>(held_config).refresh_time_s = 0.03;
  auto held = make_runner(held_config);
  for (int k = 1; k <= 2; ++k) {
    const auto a = brief->drop_one();
    const auto b = held->drop_one();
    EXPECT_EQ(a.disk_steps, b.disk_steps) << "drop " << k;
  }
  const auto a = brief->drop_one();
  const auto b = held->drop_one();
  ASSERT_TRUE(b.settled);
  const double disks = held->world().disks.size();
  EXPECT_GT(b.disk_steps - a.disk_steps, 0.9 * 0.03 / held->dt() * (disks - 5));
  EXPECT_GT(b.settle_time_s, a.settle_time_s + 0.03);
  // Asleep again at the end: with wake speeds of 10 m/s the next drop integrates the new grain
  // and little else, not the heap for another sleep time.
  const auto next = held->drop_one();
  EXPECT_LT(next.disk_steps - 5.0 * static_cast<double>(next.steps),
            0.5 * params_of<Sleeping>(held_config).sleep_time_s / held->dt() * disks);
}

// A drop cut off by its cap within the refresh time ends the refresh time with it: a run
// restored from the checkpoint after such drops goes on bit for bit as the run that was never
// interrupted. The drops settle without the refresh time, so their cap falls within it.
TEST(WakeAll, ADropCappedWithinTheRefreshTimeLeavesNothingOutsideTheCheckpoint) {
  SceneConfig c = wake_pile(effect_sleeping);
  params_of<Sleeping>(c).wake_all_every = 1;
  params_of<Sleeping>(c).refresh_time_s = 10;
  SceneConfig brief = c;
  params_of<Sleeping>(brief).refresh_time_s = 0;
  auto free = make_runner(brief);
  auto through = make_runner(c);
  auto first = make_runner(c);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(free->drop_one().settled) << "drop " << k;
    const auto ev = through->drop_one();
    // The first drop has no sleeper to refresh.
    if (k > 1) {
      EXPECT_FALSE(ev.settled) << "drop " << k;
    }
    first->drop_one();
  }
  auto resumed = make_runner(c);
  resumed->restore(first->checkpoint());
  const auto a = through->drop_one();
  const auto b = resumed->drop_one();
  EXPECT_EQ(a.disk_steps, b.disk_steps);
  EXPECT_EQ(through->world().disks.position, resumed->world().disks.position);
}

TEST(WakeAll, WakesEverySleeperAndListsItsDisks) {
  auto run = make_runner(wake_pile(effect_sleeping));
  for (int k = 0; k < 4; ++k) run->drop_one();
  World w = run->world();
  SleepState state(SleepParams{}, 9.81);
  state.grow(w);
  std::fill(state.grain_asleep().begin(), state.grain_asleep().end(), 1);
  state.grain_asleep()[0] = 0;
  state.rebuild_lists(w);
  ASSERT_TRUE(state.wake_all(w, nullptr));
  EXPECT_EQ(state.sleeping_grains(), 0);
  EXPECT_EQ(static_cast<std::int32_t>(state.awake_disks().size()), w.disks.size());
  EXPECT_EQ(static_cast<std::int32_t>(state.woken_disks().size()),
            w.disks.size() - w.grains[0].disk_count);
  EXPECT_FALSE(state.wake_all(w, nullptr));
}

// The wake rule on one contact: grain 1 sleeps, a disk of grain 0 touches one of its disks.
class WakeRule : public ::testing::Test {
 protected:
  void SetUp() override {
    auto run = make_runner(wake_pile(effect_sleeping));
    for (int k = 0; k < 2; ++k) run->drop_one();
    world_ = run->world();
    state_.grow(world_);
    state_.grain_asleep()[1] = 1;
    state_.rebuild_lists(world_);
  }
  bool wakes(double normal_speed, double normal_force, double tangential_speed = 0) {
    const auto i = world_.grains[0].first_disk, j = world_.grains[1].first_disk;
    const ContactGeometry g{{0, 1}, 1e-6, normal_speed, 1e-6, tangential_speed};
    state_.on_contact(i, j, g, PairForce{normal_force, 0}, world_);
    state_.apply_wakes(world_, nullptr);
    return state_.grain_asleep()[1] == 0;
  }
  SleepParams params_;
  World world_;
  SleepState state_{params_, 9.81};
};

TEST_F(WakeRule, AnImpactWakesTheSleeper) {
  EXPECT_TRUE(wakes(-2 * params_.wake_speed_m_s, 0));
}

TEST_F(WakeRule, ItsSupportMovingAwayWakesTheSleeper) {
  EXPECT_TRUE(wakes(2 * params_.leave_speed_m_s, 0));
}

TEST_F(WakeRule, ClosingAndLeavingHaveTheirOwnThresholds) {
  state_ = SleepState(SleepParams{.wake_speed_m_s = 0.1, .leave_speed_m_s = 0.01}, 9.81);
  state_.grow(world_);
  state_.grain_asleep()[1] = 1;
  state_.rebuild_lists(world_);
  EXPECT_FALSE(wakes(-0.05, 0));
  EXPECT_TRUE(wakes(0.05, 0));
}

// A grain running down the flank grazes the surface grains: its normal speed on them is small,
// its sliding speed is not.
TEST_F(WakeRule, AGrainSlidingAlongItWakesTheSleeper) {
  EXPECT_TRUE(wakes(0, 0, -2 * params_.slide_speed_m_s));
}

TEST_F(WakeRule, ASlowSlideLeavesItAsleep) {
  EXPECT_FALSE(wakes(0, 0, 0.5 * params_.slide_speed_m_s));
}

// Frictionless grains have no tangential force, but the contact loop must still hand the wake
// hook their sliding speed: disk i moves along the contact, across the line of centres.
TEST_F(WakeRule, TheFrictionlessContactLoopGivesTheHookTheSlidingSpeed) {
  const auto i = world_.grains[0].first_disk, j = world_.grains[1].first_disk;
  auto& d = world_.disks;
  d.position.col(i) = d.position.col(j) + Eigen::Vector2d{0, 0.9 * (d.radius[i] + d.radius[j])};
  d.velocity.col(j).setZero();
  d.velocity.col(i) = Eigen::Vector2d{0.3, -0.01};  // n = +y from j to i, t = ẑ × n = −x
  PairList pairs;
  pairs.first = {i};
  pairs.second = {j};
  pairs.effective_mass = {d.mass[i]};
  OverlapGuard guard;
  NoSpins spins;
  double seen = 0;
  add_disk_contacts<PairLaws<NormalContact>>(
      d, spins, Material{}, pairs, guard,
      [&](std::int32_t a, std::int32_t b, const ContactGeometry& g, const PairForce& f) {
        seen = g.tangential_speed;
        state_.on_contact(a, b, g, f, world_);
      });
  EXPECT_DOUBLE_EQ(seen, -0.3);
  // Closing at 1 cm/s alone would not wake it; sliding at 30 cm/s does.
  state_.apply_wakes(world_, nullptr);
  EXPECT_EQ(state_.grain_asleep()[1], 0);
}

TEST_F(WakeRule, ASlowTouchLeavesItAsleep) {
  EXPECT_FALSE(wakes(0.5 * params_.wake_speed_m_s, 0));
}

// Deep in a heap a resting grain carries many times its weight, so by default load alone
// must not wake it.
TEST_F(WakeRule, LoadAloneDoesNotWakeItByDefault) {
  EXPECT_FALSE(wakes(0, 1.0));
}

TEST_F(WakeRule, AWakeForceFactorWakesItUnderLoad) {
  state_ = SleepState(SleepParams{.wake_force_factor = 3}, 9.81);
  state_.grow(world_);
  state_.grain_asleep()[1] = 1;
  state_.rebuild_lists(world_);
  const double weight = world_.grains[1].mass_kg * 9.81;
  EXPECT_FALSE(wakes(0, 2 * weight));
  EXPECT_TRUE(wakes(0, 4 * weight));
}

}  // namespace
}  // namespace sandpile
