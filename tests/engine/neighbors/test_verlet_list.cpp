// The Verlet list keeps every pair of disks within one skin of touching, and only those, and it
// rebuilds only when a disk has moved more than half a skin since the last build.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "engine/neighbors/verlet_list.hpp"

namespace sandpile {
namespace {

constexpr double r = 1e-3, skin = 0.2e-3;

// Disks of radius r on the line y = 0 with the given centres, each its own grain.
World disks_at(const std::vector<double>& xs) {
  World w;
  for (std::size_t k = 0; k < xs.size(); ++k)
    w.disks.append({xs[k], 0.0}, r, 1e-5, static_cast<std::int32_t>(k));
  return w;
}

std::vector<std::pair<int, int>> listed(const VerletList& list) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t p = 0; p < list.pairs().size(); ++p) {
    const int a = list.pairs().first[p], b = list.pairs().second[p];
    out.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(VerletList, ListsThePairsWithinOneSkinOfTouchingAndNoOthers) {
  // 0–1 overlap, 1–2 are a gap of 0.9 skin apart, 2–3 a gap of 1.1 skins.
  const double touch = 2 * r;
  const World w =
      disks_at({0.0, touch * 0.95, touch * 1.95 + 0.9 * skin, touch * 2.95 + 2.0 * skin});
  VerletList list(skin);
  ASSERT_TRUE(list.update(w, false, AllDisks{w.disks.size()}));
  EXPECT_EQ(listed(list), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
}

TEST(VerletList, RebuildsOnlyWhenADiskHasMovedMoreThanHalfASkin) {
  World w = disks_at({0.0, 2.5 * r});
  VerletList list(skin);
  ASSERT_TRUE(list.update(w, false, AllDisks{w.disks.size()}));
  w.disks.position(0, 1) -= 0.4 * skin;
  EXPECT_FALSE(list.update(w, false, AllDisks{w.disks.size()}));
  w.disks.position(0, 1) -= 0.2 * skin;
  EXPECT_TRUE(list.update(w, false, AllDisks{w.disks.size()}));
  EXPECT_EQ(list.rebuilds(), 2);
}

}  // namespace
}  // namespace sandpile
