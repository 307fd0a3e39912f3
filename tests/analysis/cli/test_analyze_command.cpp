// The `analyze` CLI hook as main.cpp will use it: register on a CLI::App, parse an argv.
#include "analysis/cli/analyze_command.hpp"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../analyze_cli.hpp"
#include "../temp_dir.hpp"
#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"

namespace sandpile::analysis {
namespace {

using testing::Outcome;

Outcome run(std::vector<std::string> args) {
  return testing::run_analyze(register_analyze_command, std::move(args));
}

std::filesystem::path sample_file(const std::filesystem::path& dir) {
  const DiscretePowerLaw law(2.4, 2);
  Rng rng = make_rng(77);
  const auto path = dir / "sizes.txt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  for (int i = 0; i < 1500; ++i) fmt::print(f, "{}\n", i % 5 == 0 ? 0 : law.sample(rng.get()));
  std::fclose(f);
  return path;
}

TEST(AnalyzeCommand, AvalanchesJsonHasTheDocumentedKeys) {
  testing::TempDir dir;
  const auto input = sample_file(dir.path());
  const Outcome r = run({"avalanches", "--input", input.string(), "--json", "--bootstrap", "20",
                         "--seed", "3", "--threads", "2"});
  ASSERT_FALSE(r.threw) << r.err;
  for (const char* key : {"alpha", "xmin", "sigma", "n_tail", "ks_distance", "gof_p",
                          "lr_exponential", "p_exponential", "lr_lognormal", "p_lognormal",
                          "alpha_bootstrap_sd", "xmin_bootstrap_sd", "loglog_slope"}) {
    const auto at = r.out.find(fmt::format("\"{}\": ", key));
    ASSERT_NE(at, std::string::npos) << key << "\n" << r.out;
    // Every documented key carries a number here: the bootstrap ran and the fit exists.
    EXPECT_NE(r.out.compare(at + std::string(key).size() + 4, 4, "null"), 0) << key;
  }
  EXPECT_NE(r.out.find("\"n\": 1500"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.front(), '{');
}

TEST(AnalyzeCommand, AvalanchesTableAndPlot) {
  testing::TempDir dir;
  const auto input = sample_file(dir.path());
  const auto prefix = dir.path() / "fig7";
  const Outcome r =
      run({"avalanches", "--input", input.string(), "--bootstrap", "0", "--plot", prefix.string()});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("alpha"), std::string::npos);
  EXPECT_NE(r.out.find("log-log least-squares slope"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(prefix.string() + ".png"), 2000u);
  EXPECT_GT(std::filesystem::file_size(prefix.string() + ".svg"), 2000u);
}

TEST(AnalyzeCommand, BadLineNamesFileAndLine) {
  testing::TempDir dir;
  const auto input = dir.path() / "bad.txt";
  std::FILE* f = std::fopen(input.c_str(), "w");
  fmt::print(f, "1\n2\nthree\n");
  std::fclose(f);
  const Outcome r = run({"avalanches", "--input", input.string()});
  EXPECT_TRUE(r.threw);
  EXPECT_NE(r.err.find(input.string() + ":3:"), std::string::npos) << r.err;
}

TEST(AnalyzeCommand, WaitingTimesAreFittedOnRequest) {
  testing::TempDir dir;
  const auto input = sample_file(dir.path());
  const Outcome r = run({"avalanches", "--input", input.string(), "--json", "--bootstrap", "0",
                         "--waiting-times", "3"});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("waiting time"), std::string::npos);
}

TEST(AnalyzeCommand, GeometryPrintsBothBranches) {
  const Outcome r = run({"geometry", "--json", "--max-ratio", "20", "--step", "1"});
  ASSERT_FALSE(r.threw) << r.err;
  EXPECT_NE(r.out.find("\"branch\": \"lower\""), std::string::npos);
  EXPECT_NE(r.out.find("\"branch\": \"upper\""), std::string::npos);
  EXPECT_NE(r.out.find("\"peak_shape\": 0.255479"), std::string::npos) << r.out;
  const Outcome table = run({"geometry"});
  ASSERT_FALSE(table.threw) << table.err;
  EXPECT_NE(table.out.find("0.171573"), std::string::npos);  // S(2)
}

TEST(AnalyzeCommand, RequiresAnAnalysis) {
  const Outcome r = run({});
  EXPECT_TRUE(r.threw);
}

}  // namespace
}  // namespace sandpile::analysis
