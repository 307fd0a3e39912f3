// Sleeping (issue 6): resting grains stop being integrated, a hit wakes them, and a resumed
// run with sleeping is still bit-identical.
#include <gtest/gtest.h>

#include "engine/effects/disk_contact.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/effects/sleep_state.hpp"
#include "scene_fixtures.hpp"

namespace sandpile {
namespace {

// Disks at rest to the last bit: sleeping grains have their velocity set to exactly zero.
int frozen_disks(const World& w) {
  int n = 0;
  for (std::int32_t k = 0; k < w.disks.size(); ++k) n += w.disks.velocity.col(k).isZero(0.0);
  return n;
}

SceneConfig pile(unsigned extra) {
  auto c = test::composite_scene(effect_gravity | effect_platform | extra);
  c.seed = 4;
  c.drop.grains = 12;
  return c;
}

TEST(Sleeping, ASettledPileFallsAsleepAndDropsCostOnlyTheAwakeDisks) {
  auto awake = make_runner(pile(0));
  auto sleepy = make_runner(pile(effect_sleeping));
  double cost_awake = 0, cost_sleepy = 0;
  for (int k = 0; k < 12; ++k) {
    const auto a = awake->drop_one();
    const auto s = sleepy->drop_one();
    EXPECT_TRUE(s.settled);
    cost_awake += a.disk_steps;
    cost_sleepy += s.disk_steps;
    // Without sleeping every disk is integrated at every step.
    EXPECT_DOUBLE_EQ(a.disk_steps, static_cast<double>(a.steps) * awake->world().disks.size());
  }
  EXPECT_LT(cost_sleepy, 0.8 * cost_awake);
  // A settled drop (every disk below v_rest) still has grains above the sleep speed, and a
  // refresh may have set a few creeping; within 0.1 s more the whole pile sleeps, and the pile
  // without sleeping does not freeze in 30 ms.
  const auto chunk = std::llround(0.01 / sleepy->dt());
  for (int k = 0; k < 10 && frozen_disks(sleepy->world()) < sleepy->world().disks.size(); ++k)
    sleepy->advance(chunk);
  awake->advance(3 * chunk);
  EXPECT_EQ(frozen_disks(awake->world()), 0);
  EXPECT_EQ(frozen_disks(sleepy->world()), sleepy->world().disks.size());
}

TEST(Sleeping, AGrainLandingOnASleepingHeapWakesWhatItHits) {
  auto c = pile(effect_sleeping);
  auto run = make_runner(c);
  for (int k = 0; k < 8; ++k) run->drop_one();
  // Let everything fall asleep, then drop one more and look at the heap during its landing.
  run->advance(20000);
  ASSERT_EQ(frozen_disks(run->world()), run->world().disks.size());
  const auto before = run->world().disks.position;
  run->drop_one();
  const auto& after = run->world().disks.position;
  int moved = 0;
  for (Eigen::Index k = 0; k < before.cols(); ++k)
    moved += (after.col(k) - before.col(k)).norm() > 1e-9;
  EXPECT_GT(moved, 0);
}

TEST(Sleeping, ResumedRunWithSleepingIsBitIdentical) {
  auto c = pile(effect_sleeping);
  c.drop.grains = 6;
  auto whole = make_runner(c);
  for (int k = 0; k < 6; ++k) whole->drop_one();
  auto first = make_runner(c);
  for (int k = 0; k < 3; ++k) first->drop_one();
  auto resumed = make_runner(c);
  resumed->restore(first->checkpoint());
  for (int k = 0; k < 3; ++k) resumed->drop_one();
  EXPECT_EQ(resumed->world().disks.position, whole->world().disks.position);
  EXPECT_EQ(resumed->world().disks.velocity, whole->world().disks.velocity);
}

TEST(Sleeping, ASleepSpeedOfZeroIsTheSceneWithoutSleepingBitForBit) {
  auto plain = make_runner(pile(0));
  auto c = pile(effect_sleeping);
  c.sleep.sleep_speed_m_s = 0;
  auto never = make_runner(c);
  for (int k = 0; k < 4; ++k) {
    const auto a = plain->drop_one();
    const auto b = never->drop_one();
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.disk_steps, b.disk_steps);
  }
  EXPECT_EQ(plain->world().disks.position, never->world().disks.position);
  EXPECT_EQ(plain->world().disks.velocity, never->world().disks.velocity);
}

TEST(Sleeping, RestoringWithASleepSpeedOfZeroWakesEveryGrain) {
  auto c = pile(effect_sleeping);
  auto run = make_runner(c);
  for (int k = 0; k < 6; ++k) run->drop_one();
  run->advance(20000);
  ASSERT_GT(frozen_disks(run->world()), run->world().disks.size() / 2);
  c.sleep.sleep_speed_m_s = 0;
  auto awake = make_runner(c);
  awake->restore(run->checkpoint());
  const auto ev = awake->drop_one();
  EXPECT_DOUBLE_EQ(ev.disk_steps, static_cast<double>(ev.steps) * awake->world().disks.size());
}

// Puts every grain of `w` to sleep and runs the settle check with `params`; returns who woke.
std::vector<bool> woken_by_check(const World& w, const SleepParams& params) {
  SleepState state(params, 9.81);
  state.grow(w);
  std::fill(state.grain_asleep().begin(), state.grain_asleep().end(), 1);
  state.rebuild_lists(w);
  state.wake_unbalanced(w, Material{}.normal_stiffness, false);
  std::vector<bool> out;
  for (const auto a : state.grain_asleep()) out.push_back(a == 0);
  return out;
}

// A settled pile whose grains all sleep, every sleeper in balance; the checks below move one
// grain by hand, as the awake grains of a drop would, and look at whom the balance check wakes.
class BalanceCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    auto c = pile(effect_sleeping);
    c.sleep = balanced;
    auto run = make_runner(c);
    for (int k = 0; k < 12; ++k) run->drop_one();
    run->advance(20000);
    w = run->world();
    ASSERT_EQ(frozen_disks(w), w.disks.size());
    for (std::int32_t g = 0; g < w.grain_count(); ++g)
      if (height(g) > height(top)) top = g;
  }
  double height(std::int32_t g) const {
    const auto& gr = w.grains[static_cast<std::size_t>(g)];
    return w.disks.position.row(1).segment(gr.first_disk, gr.disk_count).mean();
  }
  void shift_top(const Eigen::Vector2d& by) {
    const auto& gr = w.grains[static_cast<std::size_t>(top)];
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k)
      w.disks.position.col(k) += by;
  }
  // The grains whose disks overlap a disk of `g`.
  std::vector<bool> touching(std::int32_t g) const {
    std::vector<bool> t(w.grains.size(), false);
    const auto& d = w.disks;
    for (std::int32_t i = 0; i < d.size(); ++i)
      for (std::int32_t j = 0; j < d.size(); ++j)
        if (d.grain[static_cast<std::size_t>(i)] == g &&
            d.grain[static_cast<std::size_t>(j)] != g &&
            (d.position.col(i) - d.position.col(j)).norm() < d.radius[i] + d.radius[j])
          t[static_cast<std::size_t>(d.grain[static_cast<std::size_t>(j)])] = true;
    return t;
  }
  // Puts every grain to sleep and runs the check; returns who woke.
  std::vector<bool> woken() { return woken_with(balanced); }
  std::vector<bool> woken_with(const SleepParams& params) const {
    return woken_by_check(w, params);
  }
  // The moved grain `top` woke, and no grain outside `around` did.
  void expect_woken_around(const std::vector<bool>& around, const std::vector<bool>& awake) const {
    EXPECT_TRUE(awake[static_cast<std::size_t>(top)]);
    for (std::int32_t g = 0; g < w.grain_count(); ++g) {
      if (g != top && !around[static_cast<std::size_t>(g)]) {
        EXPECT_FALSE(awake[static_cast<std::size_t>(g)]) << "grain " << g;
      }
    }
  }
  // Wake speeds of 5 cm/s and no refresh: with them every sleeper of this pile ends in
  // balance. advance() runs no settle check, so nothing promises that at other settings: a
  // grain may fall asleep in balance and be left out of it by neighbours that move on without
  // waking it (at 1 cm/s one grain of this pile ends out of balance).
  static SleepParams with_balance() {
    SleepParams p;
    p.balance_fraction = 0.2;
    p.wake_speed_m_s = p.leave_speed_m_s = p.slide_speed_m_s = 5e-2;
    p.wake_all_every = 0;
    return p;
  }
  const SleepParams balanced = with_balance();
  World w;
  std::int32_t top = 0;
};

TEST_F(BalanceCheck, ASettledPileIsInBalance) {
  const auto awake = woken();
  EXPECT_EQ(std::count(awake.begin(), awake.end(), true), 0);
}

// The topmost grain lifted off the pile, as a support sliding away too slowly to wake it would
// leave it: it wakes. So may the grains it rested on, relieved of its weight; grains it touches
// neither before nor after stay asleep.
TEST_F(BalanceCheck, AGrainLeftHangingWakesAndOnlyWhatItRestedOn) {
  auto around = touching(top);
  shift_top({0, 1e-3});
  const auto now = touching(top);  // it may have been lifted into a neighbour's corner
  for (std::size_t g = 0; g < around.size(); ++g) around[g] = around[g] || now[g];
  expect_woken_around(around, woken());
}

// A grain pressed into the heap, as the load of a grain put on a sleeping heap presses: it is
// pushed up by more than its weight and wakes, and so do grains under it, which carry a load
// they never felt, so that they can pass it on. Grains it does not touch stay asleep. The
// support test alone wakes none of them.
TEST_F(BalanceCheck, AGrainPressedIntoTheHeapWakesWhatCarriesIt) {
  // The highest grain that rests on another grain, one a millimetre or more lower.
  std::int32_t pressed = -1;
  for (std::int32_t g = 0; g < w.grain_count(); ++g) {
    const auto t = touching(g);
    for (std::int32_t h = 0; h < w.grain_count(); ++h)
      if (t[static_cast<std::size_t>(h)] && height(h) < height(g) - 1e-3 &&
          (pressed < 0 || height(g) > height(pressed)))
        pressed = g;
  }
  ASSERT_GE(pressed, 0);
  top = pressed;
  shift_top({0, -1e-5});
  const auto under = touching(top);
  const auto awake = woken();
  expect_woken_around(under, awake);
  EXPECT_GT(std::count(awake.begin(), awake.end(), true), 1);
}

// Without the balance check (the default) only the support test runs: a lifted grain wakes
// and nothing else, since the grains it rested on are still held up; a pressed one wakes none.
TEST_F(BalanceCheck, TheDefaultSupportTestWakesOnlyAGrainLeftHanging) {
  const World resting = w;
  shift_top({0, 1e-3});
  const auto lifted = woken_with(SleepParams{});
  for (std::int32_t g = 0; g < w.grain_count(); ++g)
    EXPECT_EQ(lifted[static_cast<std::size_t>(g)], g == top) << "grain " << g;
  w = resting;
  shift_top({0, -1e-5});
  const auto pressed = woken_with(SleepParams{});
  EXPECT_EQ(std::count(pressed.begin(), pressed.end(), true), 0);
}

// A grain the balance check woke does not fall asleep again before the drop ends, however
// still it is: otherwise a load would pass back and forth between sleeping layers, one settle
// check at a time. Once the drop releases the holds, it sleeps as any other grain.
TEST_F(BalanceCheck, AGrainWokenOutOfBalanceStaysAwakeUntilTheDropEnds) {
  shift_top({0, 1e-3});
  SleepState state(balanced, 9.81);
  state.grow(w);
  std::fill(state.grain_asleep().begin(), state.grain_asleep().end(), 1);
  state.rebuild_lists(w);
  ASSERT_TRUE(state.wake_unbalanced(w, Material{}.normal_stiffness, false));
  Integrator integ(IntegratorChoice::parse("gear6"), 1e-6);
  integ.resize(w.disks.size(), false);
  w.disks.force.setZero();   // in balance, so only the hold can keep it awake
  const double later = 1.0;  // far beyond the sleep time; every disk is at rest
  state.update(w, nullptr, integ, later);
  state.update(w, nullptr, integ, later + 1);
  EXPECT_EQ(state.grain_asleep()[static_cast<std::size_t>(top)], 0);
  state.release_holds();
  state.update(w, nullptr, integ, later + 2);
  state.update(w, nullptr, integ, later + 3);
  EXPECT_EQ(state.grain_asleep()[static_cast<std::size_t>(top)], 1);
}

// One grain on a wall floor, resting on its two lower corners. Their floor contacts carry its
// weight between them, so the net force is zero; an uneven share leaves only a torque, of
// (share difference) × weight × L/2, and the check wakes the grain once that exceeds
// balance (0.2) × weight × L.
bool wakes_on_uneven_corners(double share_difference) {
  World w;
  const double side = 3e-3, r = 0.75e-3, k = Material{}.normal_stiffness;
  const double centre_y = r + side / 2;  // the lower corners just touch the floor
  add_composite_grain(w, CompositeGrainSpec{{0, centre_y}, side, r}, 2500);
  const double weight = w.grains[0].mass_kg * 9.81;
  double share = 0.5 + share_difference / 2;
  for (std::int32_t d = 0; d < 4; ++d) {
    if (w.disks.position(1, d) > centre_y) continue;
    w.disks.position(1, d) -= share * weight / k;  // an overlap that carries `share` of the weight
    share = 1 - share;
  }
  SleepParams p;
  p.balance_fraction = 0.2;
  SleepState state(p, 9.81);
  state.grow(w);
  state.grain_asleep()[0] = 1;
  state.rebuild_lists(w);
  return state.wake_unbalanced(w, k, true);
}

TEST(BalanceCheckTorque, AGrainTippedOnItsCornersWakesAndOneEvenlyBorneDoesNot) {
  EXPECT_FALSE(wakes_on_uneven_corners(0));
  EXPECT_FALSE(wakes_on_uneven_corners(0.3));  // torque 0.15 weight × L
  EXPECT_TRUE(wakes_on_uneven_corners(0.6));   // torque 0.3 weight × L
}

// Wake speeds no impact reaches: each new grain comes to rest on a rigid heap whose sleepers
// never take up its weight. `wake_all_every` wakes the whole heap at the end of every n-th
// drop, which then falls asleep again after the sleep time (no refresh time).
SceneConfig rigid_pile(std::int64_t wake_all_every) {
  auto c = pile(effect_sleeping);
  c.sleep.wake_speed_m_s = c.sleep.leave_speed_m_s = c.sleep.slide_speed_m_s = 10;
  c.sleep.wake_all_every = wake_all_every;
  c.sleep.refresh_time_s = 0;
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
    EXPECT_GE(ev.disk_steps,
              0.9 * c.sleep.sleep_time_s / refreshed->dt() * refreshed->world().disks.size());
  }
  auto never_asleep = make_runner(pile(0));
  for (int k = 0; k < 12; ++k) never_asleep->drop_one();
  // A settled drop leaves a few grains still creeping below v_rest, sleeping or not (4 of 12
  // without sleeping, 2 refreshed, 9 rigid).
  const auto unbalanced_free = count_true(woken_by_check(never_asleep->world(), check));
  EXPECT_GE(count_true(woken_by_check(rigid->world(), check)), unbalanced_free + 3);
  EXPECT_LE(count_true(woken_by_check(refreshed->world(), check)), unbalanced_free + 1);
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
  EXPECT_GT(b.disk_steps - a.disk_steps,
            0.9 * c.sleep.sleep_time_s / third->dt() * (third->world().disks.size() - 5));
}

// A refresh time keeps the whole heap awake for that long: the refreshed drop costs at least
// every disk for the refresh time on top of the drop without it, and ends with the heap asleep
// again. Before the refresh the two drops are the same, bit for bit.
TEST(WakeAll, ARefreshTimeKeepsTheWholeHeapAwakeThatLong) {
  auto brief = make_runner(rigid_pile(3));
  SceneConfig held_config = rigid_pile(3);
  held_config.sleep.refresh_time_s = 0.03;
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
            0.5 * held_config.sleep.sleep_time_s / held->dt() * disks);
}

// A drop cut off by its cap within the refresh time ends the refresh time with it: a run
// restored from the checkpoint after such drops goes on bit for bit as the run that was never
// interrupted. The drops settle without the refresh time, so their cap falls within it.
TEST(WakeAll, ADropCappedWithinTheRefreshTimeLeavesNothingOutsideTheCheckpoint) {
  SceneConfig c = pile(effect_sleeping);
  c.sleep.wake_all_every = 1;
  c.sleep.refresh_time_s = 10;
  SceneConfig brief = c;
  brief.sleep.refresh_time_s = 0;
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
  auto run = make_runner(pile(effect_sleeping));
  for (int k = 0; k < 4; ++k) run->drop_one();
  const World w = run->world();
  SleepState state(SleepParams{}, 9.81);
  state.grow(w);
  std::fill(state.grain_asleep().begin(), state.grain_asleep().end(), 1);
  state.grain_asleep()[0] = 0;
  state.rebuild_lists(w);
  ASSERT_TRUE(state.wake_all(w));
  EXPECT_EQ(state.sleeping_grains(), 0);
  EXPECT_EQ(static_cast<std::int32_t>(state.awake_disks().size()), w.disks.size());
  EXPECT_EQ(static_cast<std::int32_t>(state.woken_disks().size()),
            w.disks.size() - w.grains[0].disk_count);
  EXPECT_FALSE(state.wake_all(w));
}

// The wake rule on one contact: grain 1 sleeps, a disk of grain 0 touches one of its disks.
class WakeRule : public ::testing::Test {
 protected:
  void SetUp() override {
    auto run = make_runner(pile(effect_sleeping));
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
    state_.apply_wakes(world_);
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
  state_.apply_wakes(world_);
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
