// The two-pass disk contacts of a team (engine/effects/split_disk_contacts.hpp) against the
// serial loop on the same state: the same forces, torques, hook calls in the same order and the
// same first overlap trip, bit for bit, with and without rotation.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstring>
#include <tuple>
#include <vector>

#include "engine/effects/coulomb_friction.hpp"
#include "engine/effects/normal_contact.hpp"
#include "engine/effects/split_disk_contacts.hpp"
#include "engine/state/rng.hpp"

namespace sandpile {
namespace {

struct Recorder {
  std::vector<std::tuple<std::int32_t, std::int32_t, double, double, double>> calls;
  void operator()(std::int32_t i, std::int32_t j, const ContactGeometry& g, const PairForce& f) {
    calls.emplace_back(i, j, g.overlap_m, g.tangential_speed, f.normal);
  }
};

// 700 disks shaken into a 5 cm × 3 cm box, so that most of them touch two or more others.
// With signed_zeros, the force and torque sums of two disks in three start at −0.0 or +0.0
// (gravity of 0 starts a sum at −0.0), where adding a zero for a pair that does not touch
// must leave the serial loop's sign.
struct Packing {
  World world;
  Spins spins;
  explicit Packing(std::uint64_t seed, bool signed_zeros = false) {
    Rng rng(seed, RngStream::platform);
    auto& d = world.disks;
    for (int k = 0; k < 700; ++k) {
      const double r = 1.3e-3 + 0.4e-3 * rng.uniform();
      const std::int32_t i =
          d.append({0.05 * rng.uniform(), 0.03 * rng.uniform()}, r, 2650 * 3.14159 * r * r, k / 5);
      d.velocity.col(i) = Eigen::Vector2d{rng.uniform() - 0.5, rng.uniform() - 0.5};
      d.force.col(i) = Eigen::Vector2d{1e-4 * rng.uniform(), -1e-3 * rng.uniform()};
      spins.append(0.5 * d.mass[i] * r * r, 0, 50 * (rng.uniform() - 0.5));
      spins.torque[i] = 1e-9 * rng.uniform();
      if (signed_zeros && k % 3 != 2) {
        const double zero = k % 3 == 0 ? -0.0 : 0.0;
        d.force.col(i).setConstant(zero);
        spins.torque[i] = zero;
      }
    }
    // Beside the box, pairs 0.1 mm apart: within the list's skin but not touching, so that
    // their disks' sums get nothing but the zeros of pairs that do not touch.
    for (int k = 0; signed_zeros && k < 40; ++k) {
      const double r = 1.5e-3;
      const double x = 0.07 + 0.01 * (k / 2) + (k % 2) * (2 * r + 1e-4);
      const std::int32_t i = d.append({x, 0.01}, r, 2650 * 3.14159 * r * r, 140 + k);
      d.velocity.col(i).setZero();
      d.force.col(i).setConstant(-0.0);
      spins.append(0.5 * d.mass[i] * r * r, 0, 0);
      spins.torque[i] = -0.0;
    }
  }
};

bool equal_bits(const double* a, const double* b, Eigen::Index n) {
  return std::memcmp(a, b, static_cast<std::size_t>(n) * sizeof(double)) == 0;
}

template <class Laws>
void expect_split_equals_serial(double guard_fraction, bool signed_zeros = false) {
  Packing serial(3, signed_zeros), split(3, signed_zeros);
  VerletList list(0.3e-3);
  list.update(serial.world, false, AllDisks{serial.world.disks.size()});
  ASSERT_GT(list.pairs().size(), 1000u);
  Material mat;
  OverlapGuard g1, g2;
  g1.max_fraction = g2.max_fraction = guard_fraction;
  Recorder r1, r2;
  typename Laws::SpinState s1, s2;
  if constexpr (Laws::needs_rotation) {
    s1 = serial.spins;
    s2 = split.spins;
  }
  add_disk_contacts<Laws>(serial.world.disks, s1, mat, list.pairs(), g1, r1);
  for (int threads : {2, 3}) {
    Packing fresh(3, signed_zeros);
    auto s = s2;
    OverlapGuard g = g2;
    Recorder r;
    WorkerTeam team(threads, 0);
    SplitContactScratch scratch;
    add_disk_contacts_split<Laws>(fresh.world.disks, s, mat, list, g, r, team, scratch);
    const auto& f1 = serial.world.disks.force;
    EXPECT_TRUE(equal_bits(f1.data(), fresh.world.disks.force.data(), f1.size()))
        << threads << " threads: forces differ";
    if constexpr (Laws::needs_rotation) {
      EXPECT_TRUE(equal_bits(s1.torque.data(), s.torque.data(), s1.torque.size()))
          << threads << " threads: torques differ";
    }
    EXPECT_EQ(r.calls, r1.calls) << threads << " threads";
    EXPECT_EQ(g.tripped, g1.tripped);
    EXPECT_EQ(g.first, g1.first);
    EXPECT_EQ(g.second, g1.second);
    EXPECT_EQ(g.fraction, g1.fraction);
  }
  EXPECT_GT(r1.calls.size(), 300u) << "too few contacts to test anything";
}

TEST(SplitContacts, GiveTheSerialForcesWithoutRotation) {
  expect_split_equals_serial<PairLaws<NormalContact>>(10.0);
}

TEST(SplitContacts, GiveTheSerialForcesAndTorquesWithFriction) {
  expect_split_equals_serial<PairLaws<NormalContact, CoulombFriction>>(10.0);
}

TEST(SplitContacts, GiveTheSerialSignsOfSumsThatStartAtZero) {
  expect_split_equals_serial<PairLaws<NormalContact, CoulombFriction>>(10.0, true);
  expect_split_equals_serial<PairLaws<NormalContact>>(10.0, true);
}

// Many pairs overlap beyond a tight guard, in every slice: the trip kept is the serial first.
TEST(SplitContacts, KeepTheSerialFirstOverlapTrip) {
  expect_split_equals_serial<PairLaws<NormalContact, CoulombFriction>>(0.05);
}

// The layout by disk is rebuilt when the pair list changes, not reused from the last list.
TEST(SplitContacts, FollowAChangedPairList) {
  Packing a(3), b(5);
  VerletList list(0.3e-3);
  WorkerTeam team(2, 0);
  SplitContactScratch scratch;
  Material mat;
  for (Packing* p : {&a, &b}) {
    Packing serial = *p;
    list.update(p->world, false, AllDisks{p->world.disks.size()});
    list.invalidate();
    OverlapGuard g1, g2;
    g1.max_fraction = g2.max_fraction = 10;
    NoSpins none;
    add_disk_contacts<PairLaws<NormalContact>>(serial.world.disks, none, mat, list.pairs(), g1);
    add_disk_contacts_split<PairLaws<NormalContact>>(p->world.disks, none, mat, list, g2,
                                                     NoContactHook{}, team, scratch);
    const auto& f1 = serial.world.disks.force;
    EXPECT_TRUE(equal_bits(f1.data(), p->world.disks.force.data(), f1.size()));
  }
}

}  // namespace
}  // namespace sandpile
