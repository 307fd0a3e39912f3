// Input limits (issue 35, item 8): a study or scene that is not a regular file, or is above
// 1 MiB, is refused before it is read; an axis above 1000 values and a study above 100,000 runs
// are refused before they are built (--force lifts the counts). Each refusal is quick, names
// the file and the key, and writes nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

// Runs `sandpile args` and checks it is refused within seconds, with exit 1.
Ran refused_quickly(const std::filesystem::path& dir, const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const Ran r = run_in(dir, args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 1) << args << ": " << r.err;
  EXPECT_LT(seconds, 10) << args;
  EXPECT_TRUE(r.out.empty()) << args << ": " << r.out.substr(0, 300);
  return r;
}

TEST(InputLimits, FilesThatAreNotRegularAreRefusedBeforeReading) {
  const auto dir = test_dir();
  std::filesystem::create_directory(dir / "scenes");
  const Ran zero = refused_quickly(dir, "check /dev/zero");
  EXPECT_TRUE(has(zero.err, "/dev/zero: not a regular file") ||
              has(zero.err, "/dev/zero: it is not a regular file"))
      << zero.err;
  const Ran simulate = refused_quickly(dir, "simulate /dev/zero");
  EXPECT_TRUE(has(simulate.err, "/dev/zero")) << simulate.err;
  for (const std::string base : {"/dev/zero", "scenes"}) {
    write_file(dir / "s.toml", "[study]\nname = \"s\"\nbase = \"" + base + "\"\n");
    const Ran r = refused_quickly(dir, "check s.toml");
    EXPECT_TRUE(has(r.err, "key 'study.base'")) << r.err;
    EXPECT_TRUE(has(r.err, base == "scenes" ? "a folder" : "not a regular file")) << r.err;
    EXPECT_FALSE(has(r.err, "[scene]")) << r.err;
  }
}

TEST(InputLimits, AnUnreadableFileSaysWhy) {
  const auto dir = test_dir();
  const Ran r = refused_quickly(dir, "check missing.toml");
  EXPECT_TRUE(has(r.err, "missing.toml")) << r.err;
  EXPECT_TRUE(has(r.err, "No such file or directory")) << r.err;
}

TEST(InputLimits, AStudyFileAboveOneMebibyteIsRefused) {
  const auto dir = test_dir();
  write_file(dir / "big.toml", tiny_study("big") + "# " + std::string(1 << 20, 'x') + "\n");
  const Ran r = refused_quickly(dir, "check big.toml");
  EXPECT_TRUE(has(r.err, "big.toml")) << r.err;
  EXPECT_TRUE(has(r.err, "more than the 1048576")) << r.err;
}

TEST(InputLimits, AnAxisAboveAThousandValuesIsRefusedByName) {
  const auto dir = test_dir();
  std::string values;
  for (int k = 0; k < 1001; ++k) values += (k ? ", " : "") + std::to_string(2 + 0.001 * k);
  write_file(dir / "axis.toml", tiny_study("axis") + "grain.L_over_r = [" + values + "]\n");
  const Ran r = refused_quickly(dir, "check axis.toml");
  EXPECT_TRUE(has(r.err, "axis.toml")) << r.err;
  EXPECT_TRUE(has(r.err, "key 'sweep.grain.L_over_r'")) << r.err;
  EXPECT_TRUE(has(r.err, "at most 1000 values")) << r.err;
  const Ran run = refused_quickly(dir, "run axis.toml --db r.sqlite");
  EXPECT_TRUE(has(run.err, "at most 1000 values")) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
}

TEST(InputLimits, AStudyAboveAHundredThousandRunsIsRefusedUnlessForced) {
  const auto dir = test_dir();
  std::string study = tiny_study("many");
  study.replace(study.find("count = 1"), 9, "count = 1000000");
  write_file(dir / "many.toml", study);
  const Ran r = refused_quickly(dir, "check many.toml");
  EXPECT_TRUE(has(r.err, "many.toml")) << r.err;
  EXPECT_TRUE(has(r.err, "key 'sweep.seeds.count'")) << r.err;
  EXPECT_TRUE(has(r.err, "--force")) << r.err;
  // A grid of 400 x 300 parameter sets, each axis within its own limit.
  std::string a, b;
  for (int k = 0; k < 400; ++k) a += (k ? ", " : "") + std::to_string(1e-3 + 1e-6 * k);
  for (int k = 0; k < 300; ++k) b += (k ? ", " : "") + std::to_string(2e-3 + 1e-6 * k);
  write_file(dir / "grid.toml",
             tiny_study("grid") + "grain.L = [" + a + "]\ndrop.height = [" + b + "]\n");
  const Ran grid = refused_quickly(dir, "check grid.toml");
  EXPECT_TRUE(has(grid.err, "at most 100000 runs")) << grid.err;
  EXPECT_TRUE(has(grid.err, "120000")) << grid.err;
}

}  // namespace
}  // namespace sandpile::cli::testing
