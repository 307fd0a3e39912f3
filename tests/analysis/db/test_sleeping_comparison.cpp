// `sandpile analyze sleeping` on synthetic piles: a reference set without sleeping, a set with
// sleeping drawn from the same distributions, and one whose slope is 3° steeper and whose large
// avalanches are cut off. The analysis must pair both with the reference, tell the faithful one
// from the lossy one, and read a reference from another database without writing to it.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../db_cli.hpp"
#include "../temp_dir.hpp"

namespace sandpile::analysis::db {
namespace {

using testing::bytes;
using testing::number;
using testing::Outcome;
using testing::run;
using testing::stored;
using testing::Synthetic;

constexpr int drops_per_pile = 100;
constexpr int piles = 4;

enum class Kind { reference, faithful, lossy };

Synthetic pile(Kind kind, int seed, std::mt19937_64& rng) {
  Synthetic r;
  const bool sleeping = kind != Kind::reference;
  r.spec.params_json = fmt::format(
      R"({{"drop":{{"grains":300}},"grain":{{"L_over_r":4}},"scene":{{"effects":["gravity","contact","platform"{}],"model":"composite","seed":{}}}{}}})",
      sleeping ? R"(,"sleeping")" : "", seed,
      kind == Kind::lossy ? R"(,"sleep":{"wake_speed":0.05})" : "");
  r.spec.id = fmt::format("{}{:02d}",
                          kind == Kind::reference ? "ref"
                          : kind == Kind::lossy   ? "lossy"
                                                  : "fair",
                          seed);
  r.spec.seed = seed, r.spec.model = "composite", r.spec.l_over_r = 4, r.spec.grains = 300;
  std::normal_distribution<double> pile_phi(25, 1.0), drop_noise(0, 0.3);
  std::geometric_distribution<int> size(0.1);
  const double phi = pile_phi(rng) + (kind == Kind::lossy ? 3 : 0);
  for (int i = 1; i <= drops_per_pile; ++i) {
    DropRecord d;
    d.drop = i;
    d.grains_in_heap = i;
    d.slope_deg = phi + drop_noise(rng);
    d.slope_fit_deg = d.slope_deg + 2;
    d.avalanche_size = size(rng);
    if (kind == Kind::lossy) d.avalanche_size = std::min<std::int64_t>(d.avalanche_size, 10);
    d.settled = kind == Kind::reference && i % 25 == 0 ? 0 : 1;
    d.wall_s = sleeping ? 0.1 : 2.0;
    r.drops.push_back(d);
  }
  return r;
}

std::vector<Synthetic> piles_of(Kind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Synthetic> runs;
  for (int s = 1; s <= piles; ++s) runs.push_back(pile(kind, s, rng));
  return runs;
}

std::vector<Synthetic> concat(std::vector<Synthetic> a, const std::vector<Synthetic>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

double mean_phi_after_half(const std::vector<Synthetic>& runs) {
  double sum = 0;
  for (const auto& r : runs)
    for (int i = drops_per_pile / 2; i < drops_per_pile; ++i) sum += r.drops[i].slope_deg;
  return sum / (double(runs.size()) * drops_per_pile / 2);
}

class SleepingAnalysis : public ::testing::Test {
 protected:
  SleepingAnalysis()
      : reference_(piles_of(Kind::reference, 1)),
        faithful_(piles_of(Kind::faithful, 2)),
        lossy_(piles_of(Kind::lossy, 3)) {}
  testing::TempDir dir_;
  std::vector<Synthetic> reference_, faithful_, lossy_;
};

TEST_F(SleepingAnalysis, PairsEachSleepingSetWithItsReferenceAndTellsTheLossyOne) {
  const auto db = testing::build_store(dir_.path() / "all.sqlite", "cmp",
                                       concat(concat(reference_, faithful_), lossy_));
  const Outcome r = run({"sleeping", db.string(), "--study", "cmp"});
  ASSERT_FALSE(r.threw) << r.err;
  // Sets in study order: 0 reference, 1 faithful, 2 lossy (its [sleep] table does not keep it
  // from its reference).
  EXPECT_EQ(number(db, stored("sleeping", "$.comparisons[0].reference")), 0);
  EXPECT_EQ(number(db, stored("sleeping", "$.comparisons[1].set")), 2);
  EXPECT_EQ(number(db, stored("sleeping", "$.comparisons[1].reference")), 0);
  EXPECT_EQ(number(db, stored("sleeping", "$.sets[0].tail_size")), 30);

  EXPECT_NEAR(number(db, stored("sleeping", "$.comparisons[0].phi_deg.difference")),
              mean_phi_after_half(faithful_) - mean_phi_after_half(reference_), 1e-9);
  EXPECT_GT(number(db, stored("sleeping", "$.comparisons[0].phi_deg.p_value")), 0.05);
  EXPECT_GT(number(db, stored("sleeping", "$.comparisons[0].ks_p_value")), 0.05);
  EXPECT_GT(number(db, stored("sleeping", "$.comparisons[0].tail_p_value")), 0.05);

  EXPECT_NEAR(number(db, stored("sleeping", "$.comparisons[1].phi_deg.difference")), 3, 2.0);
  EXPECT_LT(number(db, stored("sleeping", "$.comparisons[1].phi_deg.p_value")), 0.05);
  EXPECT_LT(number(db, stored("sleeping", "$.comparisons[1].tail_p_value")), 1e-3);
  EXPECT_LT(number(db, stored("sleeping", "$.comparisons[1].ks_p_value")), 0.05);
  EXPECT_LT(number(db, stored("sleeping", "$.comparisons[1].mean_avalanche_size.difference")), 0);
  EXPECT_EQ(number(db, stored("sleeping", "$.sets[2].piles[0].largest_avalanche")), 10);

  EXPECT_EQ(number(db, stored("sleeping", "$.sets[0].piles[0].unsettled_drops")), 4);
  EXPECT_NEAR(number(db, stored("sleeping", "$.comparisons[0].speed_up")), 20, 1e-9);
  EXPECT_NE(r.out.find("differs"), std::string::npos) << r.out;
  EXPECT_GT(std::filesystem::file_size(dir_.path() / "all-sleeping.png"), 0u);
}

TEST_F(SleepingAnalysis, TakesItsReferenceFromAnotherDatabaseAndLeavesThatAlone) {
  const auto together =
      testing::build_store(dir_.path() / "together.sqlite", "cmp", concat(reference_, faithful_));
  const auto sleeping = testing::build_store(dir_.path() / "sleeping.sqlite", "cmp", faithful_);
  const auto refs = testing::build_store(dir_.path() / "refs.sqlite", "refs", reference_);

  const Outcome alone = run({"sleeping", sleeping.string(), "--no-plot"});
  EXPECT_TRUE(alone.threw);
  EXPECT_NE(alone.err.find("0 sets without sleeping"), std::string::npos) << alone.err;
  EXPECT_NE(alone.err.find("--reference"), std::string::npos) << alone.err;

  const std::string refs_before = bytes(refs);
  const Outcome split = run({"sleeping", sleeping.string(), "--reference", refs.string(),
                             "--reference-study", "refs", "--no-plot"});
  ASSERT_FALSE(split.threw) << split.err;
  EXPECT_EQ(bytes(refs), refs_before);
  ASSERT_FALSE(run({"sleeping", together.string(), "--no-plot"}).threw);
  for (const char* path :
       {"$.comparisons[0].phi_deg.difference", "$.comparisons[0].phi_fit_deg.error",
        "$.comparisons[0].ks_statistic", "$.comparisons[0].tail_p_value"})
    EXPECT_EQ(number(sleeping, stored("sleeping", path)),
              number(together, stored("sleeping", path)))
        << path;

  // The same piles under other run ids (another model version) are not counted twice.
  std::vector<Synthetic> renamed = reference_;
  for (auto& r : renamed) r.spec.id = "v7" + r.spec.id;
  const auto again = testing::build_store(dir_.path() / "again.sqlite", "refs", renamed);
  ASSERT_FALSE(run({"sleeping", together.string(), "--study", "cmp", "--reference", again.string(),
                    "--no-plot"})
                   .threw);
  EXPECT_EQ(number(together,
                   "SELECT json_array_length(result_json, '$.sets[0].piles') FROM "
                   "analyses WHERE analysis = 'sleeping' AND options_json LIKE '%v7%'"),
            piles);

  const Outcome no_study = run({"sleeping", sleeping.string(), "--reference", refs.string(),
                                "--reference-study", "nope", "--no-plot"});
  EXPECT_TRUE(no_study.threw);
  EXPECT_NE(no_study.err.find("study 'nope' has no done runs"), std::string::npos) << no_study.err;
}

TEST_F(SleepingAnalysis, OneReferencePileStillGivesThePooledTestsButNoSpread) {
  const auto db =
      testing::build_store(dir_.path() / "one.sqlite", "cmp", concat({reference_.front()}, lossy_));
  const Outcome r = run({"sleeping", db.string(), "--study", "cmp", "--no-plot"});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("needs two piles a side"), std::string::npos) << r.out;
  EXPECT_EQ(number(db,
                   "SELECT json_type(result_json, '$.comparisons[0].phi_deg') = 'null' FROM "
                   "analyses WHERE analysis = 'sleeping'"),
            1);
  EXPECT_LT(number(db, stored("sleeping", "$.comparisons[0].ks_p_value")), 0.05);
}

TEST_F(SleepingAnalysis, RefusesASelectionWithoutSleeping) {
  const auto db = testing::build_store(dir_.path() / "refs.sqlite", "refs", reference_);
  const Outcome r = run({"sleeping", db.string(), "--no-plot"});
  EXPECT_TRUE(r.threw);
  EXPECT_NE(r.err.find("none of the selected runs has the sleeping effect"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace sandpile::analysis::db
