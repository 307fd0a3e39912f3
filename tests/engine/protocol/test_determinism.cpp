// The same scene and seed give bit-identical states; another seed gives another pile.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

// FNV-1a over the raw bits of positions and velocities.
std::uint64_t state_hash(const World& w) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const double* p, Eigen::Index n) {
    for (Eigen::Index k = 0; k < n; ++k) {
      std::uint64_t bits;
      std::memcpy(&bits, p + k, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  };
  mix(w.disks.position.data(), w.disks.position.size());
  mix(w.disks.velocity.data(), w.disks.velocity.size());
  return h;
}

std::uint64_t pile_hash(std::uint64_t seed, unsigned extra_effects) {
  auto c = test::composite_scene(effect_gravity | effect_platform | extra_effects);
  c.seed = seed;
  c.drop.grains = 4;
  auto run = make_runner(c);
  for (int k = 0; k < 4; ++k) run->drop_one();
  return state_hash(run->world());
}

TEST(Determinism, SameSceneAndSeedGiveBitIdenticalStates) {
  EXPECT_EQ(pile_hash(5, 0), pile_hash(5, 0));
  EXPECT_EQ(pile_hash(5, effect_friction), pile_hash(5, effect_friction));
  EXPECT_NE(pile_hash(5, 0), pile_hash(6, 0));
}

TEST(Checkpoint, RestoredRunContinuesBitIdentically) {
  for (unsigned extra : {0u, unsigned{effect_friction}}) {
    auto c = test::composite_scene(effect_gravity | effect_platform | extra);
    c.seed = 9;
    c.drop.grains = 6;
    auto whole = make_runner(c);
    for (int k = 0; k < 6; ++k) whole->drop_one();

    auto first = make_runner(c);
    for (int k = 0; k < 3; ++k) first->drop_one();
    const auto bytes = first->checkpoint();
    auto resumed = make_runner(c);
    resumed->restore(bytes);
    for (int k = 0; k < 3; ++k) resumed->drop_one();
    EXPECT_EQ(state_hash(resumed->world()), state_hash(whole->world()));
    EXPECT_EQ(resumed->steps(), whole->steps());
    EXPECT_EQ(resumed->drops_done(), 6);
  }
}

TEST(Checkpoint, StateOfAnotherSceneIsRefused) {
  auto c = test::composite_scene(effect_gravity | effect_platform);
  c.drop.grains = 1;
  auto a = make_runner(c);
  a->drop_one();
  auto bytes = a->checkpoint();
  auto d = test::disk_scene(effect_gravity | effect_platform | effect_friction);
  d.drop.grains = 1;
  EXPECT_THROW(make_runner(d)->restore(bytes), std::runtime_error);
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(make_runner(c)->restore(bytes), std::runtime_error);
}

}  // namespace
}  // namespace sandpile
