// The database analyses through the CLI, on a store built here with store::ResultStore: runs
// with known parameters finished with synthetic drops whose slope follows Φ = 130·S + 5.
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../db_cli.hpp"
#include "../temp_dir.hpp"
#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"
#include "engine/state/grain_geometry.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/schema.hpp"

namespace sandpile::analysis::db {
namespace {

using testing::bytes;
using testing::number;
using testing::Outcome;
using testing::run;
using testing::Synthetic;

constexpr int drops_per_run = 64;
constexpr double trend_per_drop = 0.05;  // deg per grain, in the one trending set

// Composite runs on both branches (3 seeds each), round-grain runs, and one set whose slope grows.
std::vector<Synthetic> synthetic_runs() {
  std::vector<Synthetic> runs;
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> noise(0, 0.5);
  const DiscretePowerLaw sizes(2.5, 1);
  Rng size_rng = make_rng(9);
  auto add = [&](std::string model, double a, double base, double trend, int seed) {
    Synthetic r;
    r.spec.params_json = fmt::format(
        R"({{"grain":{{"L_over_r":{}}},"scene":{{"model":"{}","seed":{}}},"trend":{}}})", a, model,
        seed, trend);
    r.spec.id = fmt::format("{}{:04d}{:02d}{}", model == "disk" ? "d" : "c",
                            static_cast<int>(a * 100), seed, trend > 0 ? "t" : "f");
    r.spec.seed = seed, r.spec.model = model, r.spec.l_over_r = a, r.spec.grains = drops_per_run;
    r.spec.platform_length_m = 0.82;
    for (int i = 1; i <= drops_per_run; ++i) {
      DropRecord d;
      d.drop = i;
      d.grains_in_heap = i;
      d.heap_mass_kg = 1e-4 * i;
      d.slope_deg = base + trend * i + noise(rng);
      d.slope_fit_deg = d.slope_deg + 0.5;
      d.avalanche_size = i % 4 == 0 ? 0 : sizes.sample(size_rng.get());
      // Only every third avalanche reaches the edge: the mass signal misses the others.
      d.mass_lost_kg = d.avalanche_size >= 2 && i % 3 == 0 ? 1e-4 * d.avalanche_size : 0;
      d.d_slope_deg = 0.1 * d.avalanche_size;
      r.drops.push_back(d);
    }
    runs.push_back(std::move(r));
  };
  for (double a : {2.5, 4.0, 6.0, 8.0, 12.0, 16.0, 25.0})
    for (int seed = 1; seed <= 3; ++seed) add("composite", a, 130 * shape_value(a) + 5, 0, seed);
  for (int seed = 1; seed <= 3; ++seed) add("disk", 0, 12, 0, seed);
  for (int seed = 1; seed <= 3; ++seed) add("composite", 4.0, 20, trend_per_drop, seed);
  return runs;
}

std::filesystem::path build_store(const std::filesystem::path& dir,
                                  const std::vector<Synthetic>& runs) {
  return testing::build_store(dir / "results.sqlite", "synthetic", runs);
}

// Every table but `analyses`, as values: what the analyses must leave alone.
std::vector<store::QueryResult> other_tables(const std::filesystem::path& db) {
  store::SqliteDb c = store::open_store_read_only(db);
  std::vector<store::QueryResult> tables;
  for (const char* t :
       {"studies", "runs", "study_runs", "drops", "results", "checkpoints", "snapshots"})
    tables.push_back(store::run_query(c, fmt::format("SELECT * FROM {} ORDER BY 1, 2", t)));
  return tables;
}

class DbAnalyses : public ::testing::Test {
 protected:
  DbAnalyses() : runs_(synthetic_runs()), db_(build_store(dir_.path(), runs_)) {}
  static std::string analysis(const std::string& name, const std::string& path) {
    return testing::stored(name, path);
  }
  testing::TempDir dir_;
  std::vector<Synthetic> runs_;
  std::filesystem::path db_;
};

TEST_F(DbAnalyses, SlopeSeedErrorMatchesTheHandComputationAndTrendsAreTold) {
  const Outcome r = run({"slope", db_.string(), "--study", "synthetic"});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("N-independent"), std::string::npos) << r.out;
  // Set 0 is L/r = 2.5, seeds 1-3 (registration order); hand: mean of drops 33..64 per seed.
  std::vector<double> means;
  for (int k = 0; k < 3; ++k) {
    double sum = 0;
    for (int i = drops_per_run / 2; i < drops_per_run; ++i) sum += runs_[k].drops[i].slope_deg;
    means.push_back(sum / (drops_per_run / 2));
  }
  const double m = (means[0] + means[1] + means[2]) / 3;
  double ss = 0;
  for (double v : means) ss += (v - m) * (v - m);
  const std::string set0 = "$.estimators.slope_deg.sets[0]";
  EXPECT_NEAR(number(db_, analysis("slope", set0 + ".mean_deg")), m, 1e-12);
  EXPECT_NEAR(number(db_, analysis("slope", set0 + ".seed_sem_deg")),
              std::sqrt(ss / 2) / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(number(db_, analysis("slope", set0 + ".trend.consistent_with_zero")), 1);
  // The last set grows by 0.05 deg per grain: not N-independent, and the rate is recovered.
  const std::string trending = "$.estimators.slope_deg.sets[8].trend";
  EXPECT_EQ(number(db_, analysis("slope", trending + ".consistent_with_zero")), 0);
  EXPECT_NEAR(number(db_, analysis("slope", trending + ".deg_per_grain")), trend_per_drop, 0.01);
  EXPECT_GT(number(db_, analysis("slope", trending + ".ci95[0]")), 0);
  for (const char* ext : {".png", ".svg"})
    EXPECT_GT(std::filesystem::file_size(dir_.path() / (std::string("results-slope") + ext)), 0u);
}

TEST_F(DbAnalyses, SlopePlotKeyNamesEverySetAndEachRunHasItsSetsColour) {
  ASSERT_FALSE(run({"slope", db_.string(), "--study", "synthetic"}).threw);
  std::ifstream file(dir_.path() / "results-slope.gp");
  const std::string script((std::istreambuf_iterator<char>(file)),
                           std::istreambuf_iterator<char>());
  std::map<int, std::vector<std::string>> titles_by_colour;  // lc of "with lines" → its titles
  std::size_t lines = 0;
  const std::string tag = "with lines lw 2 lc ";
  for (auto at = script.find(tag); at != std::string::npos; at = script.find(tag, at + 1)) {
    ++lines;
    const int colour = std::stoi(script.substr(at + tag.size()));
    const auto quote = script.find("title '", at) + 7;
    const std::string title = script.substr(quote, script.find('\'', quote) - quote);
    auto& titles = titles_by_colour[colour];
    if (!title.empty()) titles.push_back(title);
  }
  EXPECT_GE(lines, runs_.size());          // every run, and the set means
  ASSERT_EQ(titles_by_colour.size(), 9u);  // 9 parameter sets, one colour each
  for (const auto& [colour, titles] : titles_by_colour) {
    ASSERT_EQ(titles.size(), 1u) << "colour " << colour;
    EXPECT_EQ(titles[0].rfind(fmt::format("set {}, ", colour - 1), 0), 0u) << titles[0];
    EXPECT_NE(titles[0].find("3 runs"), std::string::npos) << titles[0];
  }
}

TEST_F(DbAnalyses, ShapeRecoversTheSlopeAgainstShapeWithinItsInterval) {
  // The trending set would not lie on the line: leave it out by selecting the others.
  std::vector<std::string> args{"shape", db_.string(), "--json"};
  for (const auto& s : runs_)
    if (s.spec.id.back() == 'f') args.insert(args.end(), {"--run", s.spec.id});
  const Outcome r = run(args);
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_EQ(r.out.rfind("{\"database\":", 0), 0u) << r.out;
  const std::string c = "$.fits.combined";
  const double low = number(db_, analysis("shape", c + ".a_ci95_deg[0]"));
  const double high = number(db_, analysis("shape", c + ".a_ci95_deg[1]"));
  EXPECT_LT(low, 130);
  EXPECT_GT(high, 130);
  EXPECT_LT(high - low, 20);  // an interval that could have missed
  EXPECT_EQ(number(db_, analysis("shape", c + ".points")), 7);
  EXPECT_EQ(number(db_, analysis("shape", "$.fits.lower.points")), 4);
  EXPECT_NEAR(number(db_, analysis("shape", "$.round_mean_deg")), 12, 0.2);
  EXPECT_GT(std::filesystem::file_size(dir_.path() / "results-shape.png"), 0u);
}

TEST_F(DbAnalyses, MassCountsTheAvalanchesItMisses) {
  const Outcome r = run({"mass", db_.string(), "--threshold", "2", "--run", runs_[0].spec.id});
  ASSERT_FALSE(r.threw) << r.err;
  std::size_t avalanches = 0, missed = 0;
  for (const auto& d : runs_[0].drops)
    if (d.avalanche_size >= 2) ++avalanches, missed += d.mass_lost_kg == 0;
  ASSERT_GT(missed, 0u);
  EXPECT_EQ(number(db_, analysis("mass", "$.avalanches")), static_cast<double>(avalanches));
  EXPECT_EQ(number(db_, analysis("mass", "$.missed_by_mass")), static_cast<double>(missed));
  for (const char* name :
       {"results-mass.png", "results-mass-slope-change.svg", "results-mass-lost.png"})
    EXPECT_GT(std::filesystem::file_size(dir_.path() / name), 0u) << name;
}

TEST_F(DbAnalyses, AvalanchesFitTheSizesOfTheSelectedRuns) {
  const Outcome r =
      run({"avalanches", db_.string(), "--study", "synthetic", "--json", "--bootstrap", "0"});
  ASSERT_FALSE(r.threw) << r.err;
  std::size_t n = 0;
  for (const auto& s : runs_) n += s.drops.size();
  EXPECT_NE(r.out.find(fmt::format("\"n\": {}", n)), std::string::npos) << r.out;
  const double alpha = number(db_, analysis("avalanches", "$.alpha"));
  const double sigma = number(db_, analysis("avalanches", "$.sigma"));
  EXPECT_NEAR(alpha, 2.5, 3 * sigma);
  const Outcome w = run({"avalanches", db_.string(), "--waiting-times", "3", "--bootstrap", "0",
                         "--measure", "mass", "--no-plot"});
  ASSERT_FALSE(w.threw) << w.err;
  EXPECT_NE(w.out.find("waiting time"), std::string::npos) << w.out;
  EXPECT_EQ(number(db_, "SELECT count(*) FROM analyses WHERE analysis = 'avalanches'"), 2);
  EXPECT_GT(std::filesystem::file_size(dir_.path() / "results-avalanches-size.png"), 0u);
}

TEST_F(DbAnalyses, RerunningStoresNoDuplicateAndLeavesTheRestAlone) {
  const auto before = other_tables(db_);
  ASSERT_FALSE(run({"slope", db_.string(), "--no-plot"}).threw);
  ASSERT_FALSE(run({"mass", db_.string(), "--no-plot"}).threw);
  const std::string file_after_first = bytes(db_);
  const Outcome again = run({"slope", db_.string(), "--no-plot"});
  ASSERT_FALSE(again.threw) << again.err;
  EXPECT_NE(again.out.find("unchanged"), std::string::npos) << again.out;
  ASSERT_FALSE(run({"mass", db_.string(), "--no-plot"}).threw);
  EXPECT_EQ(bytes(db_), file_after_first);
  EXPECT_EQ(number(db_, "SELECT count(*) FROM analyses"), 2);
  // Other options are another row.
  ASSERT_FALSE(run({"slope", db_.string(), "--no-plot", "--transient", "0.25"}).threw);
  EXPECT_EQ(number(db_, "SELECT count(*) FROM analyses WHERE analysis = 'slope'"), 2);
  const auto after = other_tables(db_);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(before[i].rows == after[i].rows) << i;
}

// --json prints the database, the key and the options, then exactly the result the store keeps;
// both parse, and the stored text reads back to the printed values.
TEST_F(DbAnalyses, JsonPrintsTheStoredResultAfterItsIdentity) {
  using store::Json;
  for (const std::string name : {"slope", "shape", "mass"}) {
    const Outcome r = run({name, db_.string(), "--json", "--no-plot"});
    ASSERT_FALSE(r.threw) << r.err;
    const Json printed = Json::parse(r.out);
    store::SqliteDb c = store::open_store_read_only(db_);
    const auto row = store::run_query(
        c, "SELECT key, options_json, result_json FROM analyses WHERE analysis = '" + name + "'");
    ASSERT_EQ(row.rows.size(), 1u) << name;
    const Json stored = Json::parse(std::get<std::string>(row.rows[0][2]));
    Json expected = {{"database", db_.string()},
                     {"key", std::get<std::string>(row.rows[0][0])},
                     {"options", Json::parse(std::get<std::string>(row.rows[0][1]))}};
    for (auto it = stored.begin(); it != stored.end(); ++it) expected[it.key()] = it.value();
    EXPECT_EQ(printed, expected) << name;
    EXPECT_EQ(printed.dump(), expected.dump()) << name << ": the same keys in the same order";
  }
  // A set's parameters are JSON in the stored result, not a string holding JSON.
  const double l_over_r = number(db_,
                                 "SELECT json_extract(result_json, "
                                 "'$.estimators.slope_deg.sets[0].params.grain.L_over_r') FROM "
                                 "analyses WHERE analysis = 'slope'");
  EXPECT_EQ(l_over_r, 2.5);
}

TEST_F(DbAnalyses, ErrorsNameTheProblem) {
  const Outcome missing = run({"slope", db_.string(), "--run", "zzz"});
  EXPECT_TRUE(missing.threw);
  EXPECT_NE(missing.err.find("no run zzz"), std::string::npos) << missing.err;
  const Outcome study = run({"mass", db_.string(), "--study", "other"});
  EXPECT_TRUE(study.threw);
  EXPECT_NE(study.err.find("study 'other' has no done runs"), std::string::npos) << study.err;
}

}  // namespace
}  // namespace sandpile::analysis::db
