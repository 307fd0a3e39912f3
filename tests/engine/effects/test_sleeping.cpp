// Sleeping (issue 6): resting grains stop being integrated, a hit wakes them, and a resumed
// run with sleeping is still bit-identical.
#include <gtest/gtest.h>

#include "engine/effects/disk_contact.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/effects/sleep_state.hpp"
#include "tests/engine/effects/wake_check.hpp"
#include "tests/engine/scene_fixtures.hpp"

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
  params_of<Sleeping>(c).sleep_speed_m_s = 0;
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
  params_of<Sleeping>(c).sleep_speed_m_s = 0;
  auto awake = make_runner(c);
  awake->restore(run->checkpoint());
  const auto ev = awake->drop_one();
  EXPECT_DOUBLE_EQ(ev.disk_steps, static_cast<double>(ev.steps) * awake->world().disks.size());
}

// A settled pile whose grains all sleep, every sleeper in balance; the checks below move one
// grain by hand, as the awake grains of a drop would, and look at whom the balance check wakes.
class BalanceCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    auto c = pile(effect_sleeping);
    params_of<Sleeping>(c) = balanced;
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
    return test::woken_by_check(w, params);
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
  ASSERT_TRUE(state.wake_unbalanced(w, nullptr, Material{}.normal_stiffness, false));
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
  return state.wake_unbalanced(w, nullptr, k, true);
}

TEST(BalanceCheckTorque, AGrainTippedOnItsCornersWakesAndOneEvenlyBorneDoesNot) {
  EXPECT_FALSE(wakes_on_uneven_corners(0));
  EXPECT_FALSE(wakes_on_uneven_corners(0.3));  // torque 0.15 weight × L
  EXPECT_TRUE(wakes_on_uneven_corners(0.6));   // torque 0.3 weight × L
}

}  // namespace
}  // namespace sandpile
