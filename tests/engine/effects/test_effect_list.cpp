// The effect list generates the scene-file names, the bits, the validity rules and the pair
// kinds; these tests pin what it generates, so that a new effect cannot silently renumber the
// catalogue (run ids and checkpoints depend on the bits) or lose a rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine/effects/effect_list.hpp"
#include "engine/scene/effect_rules.hpp"
#include "engine/scene/pair_kinds.hpp"
#include "engine/scene/scene.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

TEST(EffectList, NamesAndBitsAreThoseOfTheSceneFiles) {
  // Stored scenes and masks compiled into the catalogue rely on these values.
  EXPECT_EQ(effect_gravity, 1u);
  EXPECT_EQ(effect_friction, 2u);
  EXPECT_EQ(effect_springs, 4u);
  EXPECT_EQ(effect_platform, 8u);
  EXPECT_EQ(effect_removal, 16u);
  EXPECT_EQ(effect_walls, 32u);
  EXPECT_EQ(effect_sleeping, 64u);
  std::string names;
  for (const auto& n : effect_names) names += std::string(n.name) + " ";
  EXPECT_EQ(names, "gravity contact friction springs platform removal walls sleeping ");
  EXPECT_EQ(effect_bit<NormalContact>(), 0u);  // every scene has contact
}

TEST(EffectList, EachEffectStatesItsOwnRules) {
  EXPECT_NE(invalid_effect_reason(effect_removal, GrainModel::disk).find("platform"),
            std::string::npos);
  EXPECT_EQ(invalid_effect_reason(effect_removal | effect_platform, GrainModel::disk), "");
  EXPECT_NE(invalid_effect_reason(effect_walls | effect_platform, GrainModel::disk)
                .find("cannot be combined"),
            std::string::npos);
  EXPECT_NE(invalid_effect_reason(effect_springs, GrainModel::disk).find("composite"),
            std::string::npos);
  EXPECT_NE(invalid_effect_reason(0, GrainModel::composite).find("springs"), std::string::npos);
  EXPECT_EQ(invalid_effect_reason(effect_springs | effect_friction, GrainModel::composite), "");
}

TEST(EffectList, TheCatalogueCompilesExactlyTheSetsSomeModelCanHave) {
  int valid = 0;
  for (unsigned m = 0; m < effect_mask_count; ++m) {
    const bool structural = !((m & effect_removal) && !(m & effect_platform)) &&
                            !((m & effect_walls) && (m & effect_platform));
    EXPECT_EQ(valid_effect_set(m), structural) << "mask " << m;
    valid += valid_effect_set(m) ? 1 : 0;
  }
  EXPECT_EQ(valid, 64);
}

TEST(EffectList, ASceneIsTheListInItsOrder) {
  using S = SceneOfMask<effect_gravity | effect_springs | effect_platform | effect_sleeping>::type;
  static_assert(
      std::is_same_v<S, Scene<Gravity, NormalContact, GrainSprings, PlatformContact, Sleeping>>);
  static_assert(std::is_same_v<S::Laws, PairLaws<NormalContact>>);
  static_assert(!S::needs_rotation);
  using F = SceneOfMask<effect_friction | effect_walls>::type;
  static_assert(std::is_same_v<F::Laws, PairLaws<NormalContact, CoulombFriction>>);
  static_assert(F::needs_rotation && F::Laws::needs_rotation);
}

bool has_kind(const std::vector<PairKind>& kinds, const std::string& name) {
  return std::any_of(kinds.begin(), kinds.end(), [&](const auto& k) { return k.name == name; });
}

TEST(EffectList, EachEffectAddsItsOwnPairKinds) {
  auto round = test::disk_scene(effect_gravity | effect_friction | effect_walls);
  round.bodies.push_back(test::disk_at(0, 0.01, 3e-3));
  const auto r = pair_kinds(round);
  EXPECT_EQ(r.front().name, "disk–disk contact");  // the step's reference kind comes first
  EXPECT_TRUE(has_kind(r, "disk in a packing"));
  EXPECT_TRUE(has_kind(r, "tangential damping"));
  EXPECT_TRUE(has_kind(r, "disk–floor contact"));
  EXPECT_FALSE(has_kind(r, "internal spring"));

  auto grains = test::composite_scene(effect_gravity);
  grains.bodies.push_back(test::grain_at(0, 0.01, 3e-3, 4));
  const auto g = pair_kinds(grains);
  EXPECT_TRUE(has_kind(g, "internal spring"));
  EXPECT_TRUE(has_kind(g, "corner disk of a grain"));
  EXPECT_FALSE(has_kind(g, "disk–floor contact"));
  EXPECT_FALSE(has_kind(g, "tangential damping"));
  EXPECT_FALSE(has_kind(g, "disk in a packing"));
}

}  // namespace
}  // namespace sandpile
