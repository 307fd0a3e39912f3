// The integrators update a disk's x and y together (Lanes2); every lane must get the bits the
// scalar loop over the same unknowns gives, or results would change with the build.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/integrate/gear.hpp"

namespace sandpile {
namespace {

struct Unknowns {
  std::vector<double> x, v, a;
  GearHistory hist;
};

// Disks with random positions, velocities, accelerations and higher derivatives of all scales.
Unknowns random_unknowns(int values, std::size_t disks) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1), exponent(-12, 3);
  auto draw = [&] { return mantissa(rng) * std::pow(10.0, exponent(rng)); };
  Unknowns u;
  u.hist.resize(values, 2 * disks);
  for (std::size_t e = 0; e < 2 * disks; ++e) {
    u.x.push_back(draw());
    u.v.push_back(draw());
    u.a.push_back(draw());
    for (auto& h : u.hist.higher) h[e] = draw();
  }
  return u;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

template <int Q>
void expect_lanes_equal_scalar() {
  const std::size_t disks = 37;
  const double dt = 1.46e-6;
  const Unknowns before = random_unknowns(Q, disks);
  Unknowns pairs = before, scalar = before;
  // Every other disk, as the awake list of a scene with sleeping would give them.
  std::vector<std::int32_t> list;
  std::vector<std::uint8_t> left_out(disks, 1);
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(disks); k += 2) {
    list.push_back(k);
    left_out[static_cast<std::size_t>(k)] = 0;
  }
  std::vector<std::int32_t> elements;
  for (const auto k : list) elements.insert(elements.end(), {2 * k, 2 * k + 1});
  std::vector<std::uint8_t> element_left_out(2 * disks, 1);
  for (const auto e : elements) element_left_out[static_cast<std::size_t>(e)] = 0;
  const ListedDisks by_disk{&list, &left_out}, by_element{&elements, &element_left_out};

  gear_predict<Q, 2>(pairs.x.data(), pairs.v.data(), pairs.hist, by_disk, dt);
  gear_predict<Q, 1>(scalar.x.data(), scalar.v.data(), scalar.hist, by_element, dt);
  const double* a = pairs.a.data();
  gear_correct<Q, 2>(pairs.x.data(), pairs.v.data(), pairs.hist, by_disk, dt,
                     [&]<class T>(std::size_t e) { return load_lanes<T>(a + e) * 0.75; });
  gear_correct<Q, 1>(scalar.x.data(), scalar.v.data(), scalar.hist, by_element, dt,
                     [&]<class T>(std::size_t e) { return load_lanes<T>(a + e) * 0.75; });
  EXPECT_TRUE(same_bits(pairs.x, scalar.x));
  EXPECT_TRUE(same_bits(pairs.v, scalar.v));
  for (std::size_t k = 0; k < pairs.hist.higher.size(); ++k)
    EXPECT_TRUE(same_bits(pairs.hist.higher[k], scalar.hist.higher[k])) << "r_" << k + 2;
  // The disks left out (the odd ones) were not touched.
  for (std::size_t e = 0; e < 2 * disks; ++e) {
    if ((e / 2) % 2 == 0) continue;
    EXPECT_EQ(pairs.x[e], before.x[e]) << "element " << e;
    EXPECT_EQ(pairs.v[e], before.v[e]) << "element " << e;
    for (std::size_t k = 0; k < pairs.hist.higher.size(); ++k)
      EXPECT_EQ(pairs.hist.higher[k][e], before.hist.higher[k][e]) << "element " << e;
  }
  EXPECT_NE(pairs.x[0], before.x[0]);
}

TEST(GearLanes, BothCoordinatesOfADiskTogetherGiveTheScalarBits) {
  expect_lanes_equal_scalar<3>();
  expect_lanes_equal_scalar<4>();
  expect_lanes_equal_scalar<5>();
  expect_lanes_equal_scalar<6>();
}

}  // namespace
}  // namespace sandpile
