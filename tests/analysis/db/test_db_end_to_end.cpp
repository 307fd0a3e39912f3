// A real small study, run by `sandpile run` and analysed: the analyses read what the scheduler
// writes (params_json with scene.seed, real drop columns), not only the synthetic store.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../db_cli.hpp"
#include "../temp_dir.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/schema.hpp"

namespace sandpile::analysis::db {
namespace {

// The study file with its text replacements applied, written into dir.
std::filesystem::path tiny_study(const std::filesystem::path& dir, const std::string& name,
                                 const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(std::string(SANDPILE_SOURCE_DIR "/studies/") + name);
  std::string study((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const auto at = study.find(from);
    EXPECT_NE(at, std::string::npos) << name << " has no '" << from << "'";
    if (at != std::string::npos) study.replace(at, from.size(), to);
  }
  const auto toml = dir / "tiny.toml";
  std::ofstream(toml) << study;
  return toml;
}

void run_study(const std::filesystem::path& toml, const std::filesystem::path& db) {
  const std::string command = fmt::format("'{}' run '{}' --db '{}' --threads 2 -q", SANDPILE_BINARY,
                                          toml.string(), db.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

TEST(DbEndToEnd, AnalysesReadARealSmallStudy) {
  testing::TempDir dir;
  // shape_small with 8 grains per pile instead of 20: two shapes, three seeds, seconds to run.
  const auto toml =
      tiny_study(dir.path(), "examples/shape_small.toml",
                 {{"grains = 20", "grains = 8"}, {"snapshots = [20]", "snapshots = [8]"}});
  const auto db = dir.path() / "tiny.sqlite";
  run_study(toml, db);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"slope", db.string()},
        {"shape", db.string(), "--study", "shape_small"},
        {"mass", db.string()},
        {"avalanches", db.string(), "--bootstrap", "0", "--xmin", "1"}}) {
    const testing::Outcome r = testing::run(args);
    EXPECT_FALSE(r.threw) << args[0] << ": " << r.err;
  }
  for (const char* name : {"tiny-slope.png", "tiny-slope.svg", "tiny-shape.png", "tiny-mass.png",
                           "tiny-mass-lost.svg", "tiny-avalanches-size.png"})
    EXPECT_GT(std::filesystem::file_size(dir.path() / name), 0u) << name;
  store::SqliteDb c = store::open_store_read_only(db);
  const auto rows = store::run_query(c, "SELECT analysis FROM analyses ORDER BY analysis");
  ASSERT_EQ(rows.rows.size(), 4u);
  // Runs of one shape differ only in scene.seed: two parameter sets of three seeds each.
  const auto sets = store::run_query(
      c,
      "SELECT json_array_length(result_json, '$.estimators.slope_deg.sets') FROM analyses "
      "WHERE analysis = 'slope'");
  EXPECT_EQ(std::get<std::int64_t>(sets.rows.at(0).at(0)), 2);
}

TEST(DbEndToEnd, SleepingPairsTheArmsOfARealComparisonStudy) {
  testing::TempDir dir;
  // compare.toml with 8 grains and two seeds: the sleeping effect is swept in scene.effects.
  const auto toml = tiny_study(dir.path(), "sleeping/compare.toml",
                               {{"grains = 300", "grains = 8"}, {"count = 5", "count = 2"}});
  const auto db = dir.path() / "tiny.sqlite";
  run_study(toml, db);
  const testing::Outcome r =
      testing::run({"sleeping", db.string(), "--study", "sleeping_compare", "--no-plot"});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("set 1 (sleeping) against set 0 (no sleeping)"), std::string::npos) << r.out;
  EXPECT_EQ(testing::number(db,
                            "SELECT json_array_length(result_json, '$.comparisons') FROM "
                            "analyses WHERE analysis = 'sleeping'"),
            1);
  EXPECT_EQ(testing::number(db, testing::stored("sleeping", "$.sets[0].sleeping")), 0);
  EXPECT_EQ(testing::number(db, testing::stored("sleeping", "$.sets[1].sleeping")), 1);
  EXPECT_EQ(testing::number(db, testing::stored("sleeping", "$.sets[1].piles[1].drops")), 8);
}

// The softer-contacts study of the accuracy study, one seed of 8 grains: a contact ten times
// softer carries the same weights with about ten times the overlap.
TEST(DbEndToEnd, OverlapsOfSofterContactsAreDeeper) {
  testing::TempDir dir;
  const auto toml = tiny_study(dir.path(), "accuracy/soft_contacts.toml",
                               {{"../paper/scenes", SANDPILE_SOURCE_DIR "/studies/paper/scenes"},
                                {"grains = 200", "grains = 8"},
                                {"snapshots = [200]", "snapshots = [8]"},
                                {"count = 5", "count = 1"}});
  const auto db = dir.path() / "tiny.sqlite";
  run_study(toml, db);
  const testing::Outcome r = testing::run({"overlaps", db.string()});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("set 2 (1 runs, means)"), std::string::npos) << r.out;
  // Sets come in the store's order of runs: find each by its stiffness.
  const auto set = [&](double y, const char* field) {
    for (int k = 0; k < 3; ++k)
      if (testing::number(
              db, testing::stored("overlaps", fmt::format("$.sets[{}].params.material.Y", k))) == y)
        return testing::number(db,
                               testing::stored("overlaps", fmt::format("$.sets[{}].{}", k, field)));
    ADD_FAILURE() << "no set with Y = " << y;
    return std::nan("");
  };
  EXPECT_GT(set(1e4, "base_mean"), 0);
  EXPECT_GT(set(1e3, "base_mean"), 5 * set(1e4, "base_mean"));
  EXPECT_LT(set(1e3, "base_mean"), 20 * set(1e4, "base_mean"));
  EXPECT_GT(set(3333.333333333333, "mean"), 2 * set(1e4, "mean"));
  // A study without stored piles is an error that names the database.
  const auto bare = tiny_study(dir.path(), "accuracy/soft_contacts.toml",
                               {{"../paper/scenes", SANDPILE_SOURCE_DIR "/studies/paper/scenes"},
                                {"grains = 200", "grains = 4"},
                                {"snapshots = [200]", "snapshots = []"},
                                {"count = 5", "count = 1"}});
  const auto none = dir.path() / "none.sqlite";
  run_study(bare, none);
  const testing::Outcome e = testing::run({"overlaps", none.string()});
  EXPECT_TRUE(e.threw);
  EXPECT_NE(e.err.find(none.string() + ": none of the 3 selected runs has a stored pile"),
            std::string::npos)
      << e.err;
}

}  // namespace
}  // namespace sandpile::analysis::db
