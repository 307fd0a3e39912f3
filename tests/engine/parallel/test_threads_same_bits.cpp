// Threads inside one pile change nothing but who computes what: the same scene and seed give
// the same bits with 1, 2 or 3 threads, through every kernel the team shares (integrators,
// displacement check, gravity, disk contacts with and without rotation and the wake hook,
// springs, walls) and the overlap guard's first trip. These scenes are small, so every loop is
// shared however short (min_share 1), and each thread gets a few disks or pairs.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "engine/protocol/instability.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// The raw bits of every position, velocity, force and spin.
std::vector<std::uint64_t> state_bits(const Runner& r) {
  std::vector<std::uint64_t> bits;
  auto add = [&](const double* p, Eigen::Index n) {
    for (Eigen::Index k = 0; k < n; ++k) {
      std::uint64_t b;
      std::memcpy(&b, p + k, sizeof b);
      bits.push_back(b);
    }
  };
  const auto& d = r.world().disks;
  add(d.position.data(), d.position.size());
  add(d.velocity.data(), d.velocity.size());
  add(d.force.data(), d.force.size());
  if (const Spins* s = r.spins()) {
    add(s->omega.data(), s->omega.size());
    add(s->torque.data(), s->torque.size());
  }
  return bits;
}

struct DropTrace {
  std::vector<std::int64_t> steps;
  std::vector<double> settle_time_s;
  std::vector<std::uint64_t> final_state;
};

DropTrace grow_with_threads(SceneConfig c, int threads) {
  auto run = make_runner(c);
  run->set_threads(threads, 1);
  EXPECT_EQ(run->threads(), threads);
  DropTrace t;
  for (std::int64_t k = 0; k < c.drop.grains; ++k) {
    const auto e = run->drop_one();
    t.steps.push_back(e.steps);
    t.settle_time_s.push_back(e.settle_time_s);
  }
  t.final_state = state_bits(*run);
  return t;
}

void expect_same_piles(const SceneConfig& c) {
  const auto one = grow_with_threads(c, 1);
  const auto two = grow_with_threads(c, 2);
  EXPECT_EQ(two.steps, one.steps);
  EXPECT_EQ(two.settle_time_s, one.settle_time_s);
  EXPECT_TRUE(two.final_state == one.final_state) << "the state differs";
}

TEST(ThreadsInsideAPile, CompositePileWithSleepingGivesTheSameBits) {
  for (const char* integrator : {"gear6", "verlet"}) {
    auto c = test::composite_scene(effect_gravity | effect_platform | effect_sleeping, integrator);
    c.seed = 11;
    c.drop.grains = 2;
    expect_same_piles(c);
  }
}

TEST(ThreadsInsideAPile, RoundGrainsWithFrictionGiveTheSameBits) {
  for (unsigned sleeping : {0u, unsigned{effect_sleeping}}) {
    auto c = test::disk_scene(effect_gravity | effect_platform | effect_friction | sleeping);
    c.seed = 4;
    c.drop.grains = 3;
    expect_same_piles(c);
  }
}

// A box of round frictional disks between walls, as the benchmark's: no sleeping, every disk
// moving, many contacts per slice boundary.
TEST(ThreadsInsideAPile, BoxOfFallingDisksGivesTheSameBits) {
  auto c = test::disk_scene(effect_gravity | effect_walls | effect_friction, "verlet");
  params_of<Walls>(c).width_m = 0.03;
  for (int row = 0; row < 6; ++row)
    for (int col = 0; col < 9; ++col)
      c.bodies.push_back(
          test::disk_at(0.0025 + 0.0031 * col + 0.0004 * (row % 2), 0.0016 + 0.0031 * row,
                        1.5e-3 * (1 + 0.01 * ((row + col) % 5)), 0.01 * ((col % 3) - 1), 0));
  std::vector<std::uint64_t> reference;
  for (int k : {1, 2}) {
    auto run = make_runner(c);
    run->set_threads(k, 1);
    test::run_for(*run, 0.004);
    const auto bits = state_bits(*run);
    if (k == 1)
      reference = bits;
    else
      EXPECT_TRUE(bits == reference) << k << " threads: the state differs";
  }
}

// Two pairs overlap too far in one step; whichever thread meets its pair first, the run stops
// naming the pair the serial loop meets first.
TEST(ThreadsInsideAPile, TheFirstOverlapTripIsTheSerialOne) {
  auto c = test::disk_scene(effect_gravity | effect_walls, "verlet");
  params_of<Walls>(c).width_m = 0.2;
  for (int k = 0; k < 24; ++k) c.bodies.push_back(test::disk_at(0.005 + 0.008 * k, 0.0015, 1.5e-3));
  c.bodies.push_back(test::disk_at(0.0051, 0.0016, 1.5e-3));  // deep in disk 0
  c.bodies.push_back(test::disk_at(0.1811, 0.0016, 1.5e-3));  // deep in disk 22
  c.guard.max_overlap_fraction = 0.5;
  std::string first;
  for (int k : {1, 2, 3}) {
    auto run = make_runner(c);
    run->set_threads(k, 1);
    try {
      run->advance(1);
      ADD_FAILURE() << "no trip with " << k << " threads";
    } catch (const InstabilityError& e) {
      if (k == 1)
        first = e.what();
      else
        EXPECT_EQ(std::string(e.what()), first) << k << " threads";
    }
  }
  EXPECT_NE(first.find("overlap"), std::string::npos) << first;
}

TEST(ThreadsInsideAPile, FewerThanOneThreadIsRefused) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.drop.grains = 1;
  auto run = make_runner(c);
  EXPECT_THROW(run->set_threads(0), std::invalid_argument);
  EXPECT_EQ(run->threads(), 1);
}

}  // namespace
}  // namespace sandpile
