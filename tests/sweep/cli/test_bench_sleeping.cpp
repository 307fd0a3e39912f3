// `sandpile bench --sleeping`: the same heap continued with and without sleeping. The branch
// without sleeping must integrate every disk, the sleeping one far fewer, and both must be
// measured on every compared drop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

struct Ran {
  std::string out;  // stdout and stderr
  int status = -1;  // as pclose gives it
};

Ran run_sandpile_bench(const std::string& args) {
  const std::string cmd = std::string(SANDPILE_BINARY) + " bench " + args + " 2>&1";
  Ran r;
  std::FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  while (const auto n = std::fread(buf, 1, sizeof buf, pipe)) r.out.append(buf, n);
  r.status = pclose(pipe);
  return r;
}

std::string run_bench(const std::string& args) {
  const auto r = run_sandpile_bench(args);
  EXPECT_EQ(r.status, 0) << r.out;
  return r.out;
}

// The text after `"key": ` in the one-line JSON, or npos. (No std::regex: GCC 12 warns inside it
// under the sanitizer build, and warnings are errors.)
std::size_t value_at(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto at = json.find(tag);
  if (at == std::string::npos) ADD_FAILURE() << key << " missing in " << json;
  return at == std::string::npos ? at : at + tag.size();
}

double number(const std::string& json, const std::string& key) {
  const auto at = value_at(json, key);
  return at == std::string::npos ? NAN : std::strtod(json.c_str() + at, nullptr);
}

// The value's text as printed: a number, or a whole list with its brackets.
std::string value_text(const std::string& json, const std::string& key) {
  const auto at = value_at(json, key);
  if (at == std::string::npos) return {};
  const auto end = json[at] == '[' ? json.find(']', at) + 1 : json.find_first_of(",}", at);
  return json.substr(at, end - at);
}

std::size_t list_length(const std::string& json, const std::string& key) {
  const auto at = value_at(json, key);
  if (at == std::string::npos || json[at] != '[') return 0;
  const auto end = json.find(']', at);
  if (end == at + 1) return 0;
  return 1 +
         static_cast<std::size_t>(std::count(json.begin() + static_cast<std::ptrdiff_t>(at),
                                             json.begin() + static_cast<std::ptrdiff_t>(end), ','));
}

// A composite-heap scene file in the test's temporary directory, ending with `tail`.
std::string write_scene(const std::string& name, const std::string& tail) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << "[scene]\nmodel = \"composite\"\n"
                         "effects = [\"gravity\", \"contact\", \"springs\", \"platform\"]\n"
                      << tail;
  return path;
}

TEST(BenchSleeping, ContinuesOneHeapWithAndWithoutSleepingAndMeasuresBoth) {
  const auto json = run_bench("--sleeping 6 --compare-drops 2 --json");
  // Composite grains of five disks on the default wide platform, which loses none of 6.
  const double disks = number(json, "disks");
  EXPECT_EQ(disks, 5 * 6);
  // All awake: every disk of the heap, and the new grain's, is integrated at every step.
  EXPECT_GE(number(json, "awake_mean_awake_disks"), disks + 5);
  EXPECT_LT(number(json, "sleeping_mean_awake_disks"), number(json, "awake_mean_awake_disks"));
  // Growing with sleeping: at least the falling grain's disks, and never more than the heap.
  EXPECT_GE(number(json, "grow_mean_awake_disks"), 5);
  EXPECT_LT(number(json, "grow_mean_awake_disks"), disks);
  // Wall-time ratios are the benchmark's business, not a test's: only that they are reported.
  EXPECT_TRUE(std::isfinite(number(json, "speedup_per_drop")));
  for (const auto* branch : {"sleeping", "awake"}) {
    const std::string b = branch;
    const double phi = number(json, b + "_slope_deg");
    EXPECT_GT(phi, 5) << b;
    EXPECT_LT(phi, 60) << b;
    EXPECT_TRUE(std::isfinite(number(json, b + "_slope_fit_deg"))) << b;
    EXPECT_EQ(list_length(json, b + "_avalanche_sizes"), 2u) << b;
  }
}

// --scene takes the heap from a file: here one where nothing may sleep, so both branches
// integrate every disk. Its grain count (500) gives way to --sleeping's 4 + 1.
TEST(BenchSleeping, TakesTheHeapFromASceneFileWithItsThresholds) {
  const std::string path =
      write_scene("bench_sleeping_scene.toml", "[drop]\ngrains = 500\n[sleep]\nspeed = 0\n");
  const auto json = run_bench("--sleeping 4 --compare-drops 1 --json --scene " + path);
  const double disks = number(json, "disks");
  EXPECT_EQ(disks, 5 * 4);
  EXPECT_GE(number(json, "sleeping_mean_awake_disks"), disks + 5);
  EXPECT_EQ(number(json, "sleeping_mean_awake_disks"), number(json, "awake_mean_awake_disks"));
  std::remove(path.c_str());
}

// --paired: the branch with every grain awake is the main line, drop for drop the same as
// without --paired; the branch with sleeping restarts from its state before each drop.
TEST(BenchSleeping, PairedDropsStartFromTheAwakeBranchWhichRunsAsBefore) {
  const std::string args = "--sleeping 4 --compare-drops 2 --json";
  const auto plain = run_bench(args);
  const auto paired = run_bench(args + " --paired");
  for (const auto* key : {"awake_slope_deg", "awake_slope_fit_deg", "awake_mean_awake_disks"})
    EXPECT_EQ(value_text(paired, key), value_text(plain, key)) << key;
  EXPECT_EQ(value_text(paired, "awake_avalanche_sizes"),
            value_text(plain, "awake_avalanche_sizes"));
  EXPECT_LT(number(paired, "sleeping_mean_awake_disks"), number(paired, "awake_mean_awake_disks"));
  EXPECT_EQ(list_length(paired, "sleeping_avalanche_sizes"), 2u);
}

// With a sleep time longer than any drop nothing falls asleep, so a drop run with sleeping from
// the awake branch's state must repeat that branch's drop bit for bit. A sleeping branch that
// started elsewhere (its own heap, or the grown heap each time) would not.
TEST(BenchSleeping, PairedDropsWhereNothingFallsAsleepRepeatTheAwakeDrops) {
  const std::string path =
      write_scene("bench_sleeping_paired.toml", "[drop]\ngrains = 1\n[sleep]\ntime = 100\n");
  const auto json = run_bench("--sleeping 4 --compare-drops 2 --json --paired --scene " + path);
  for (const auto* key : {"slope_deg", "slope_fit_deg", "mean_awake_disks"})
    EXPECT_EQ(number(json, std::string("sleeping_") + key),
              number(json, std::string("awake_") + key))
        << key;
  EXPECT_EQ(value_text(json, "sleeping_avalanche_sizes"),
            value_text(json, "awake_avalanche_sizes"));
  std::remove(path.c_str());
}

// --compare-sleep gives the compared drops with sleeping their own thresholds, here a sleep
// time longer than any drop: they must repeat the awake drops bit for bit, while the heap grows
// as it does without the option.
TEST(BenchSleeping, ComparedDropsTakeTheirThresholdsFromCompareSleep) {
  const std::string path =
      write_scene("bench_sleeping_compare.toml", "[drop]\ngrains = 1\n[sleep]\ntime = 100\n");
  const std::string args = "--sleeping 4 --compare-drops 2 --json --paired";
  const auto plain = run_bench(args);
  const auto json = run_bench(args + " --compare-sleep " + path);
  for (const auto* key : {"grow_simulated_s", "grow_mean_awake_disks"})
    EXPECT_EQ(value_text(json, key), value_text(plain, key)) << key;
  EXPECT_LT(number(plain, "sleeping_mean_awake_disks"), number(plain, "awake_mean_awake_disks"));
  EXPECT_EQ(number(json, "sleeping_mean_awake_disks"), number(json, "awake_mean_awake_disks"));
  EXPECT_EQ(value_text(json, "sleeping_slope_deg"), value_text(json, "awake_slope_deg"));
  std::remove(path.c_str());
}

// --hold leaves each compared state alone without a new grain. A settled heap of four grains
// displaces none in 50 ms; one whose drops are cut off after 3 ms, with the grain still in the
// air (it falls 35 ms), displaces at least that grain, awake or with sleeping.
TEST(BenchSleeping, HoldCountsTheGrainsAStateDisplacesWithoutANewOne) {
  const std::string args = "--sleeping 4 --compare-drops 2 --json --paired --hold 0.05";
  const auto settled = run_bench(args);
  EXPECT_EQ(value_text(settled, "awake_hold_displaced"), "[0, 0]");
  EXPECT_EQ(value_text(settled, "sleeping_hold_displaced"), "[0, 0]");
  const std::string path =
      write_scene("bench_sleeping_hold.toml", "[drop]\ngrains = 1\nmax_time = 0.003\n");
  const auto falling = run_bench(args + " --scene " + path);
  for (const auto* key : {"awake_hold_displaced", "sleeping_hold_displaced"}) {
    const auto list = value_text(falling, key);
    EXPECT_EQ(list_length(falling, key), 2u) << key;
    EXPECT_EQ(list.find("[0"), std::string::npos) << key << " " << list;
    EXPECT_EQ(list.find(" 0]"), std::string::npos) << key << " " << list;
  }
  std::remove(path.c_str());
}

// A bad --compare-sleep file is refused, naming the file and the key, before the heap grows
// (which for 1100 grains takes hours): no progress of the growth comes first.
TEST(BenchSleeping, ABadCompareSleepFileFailsBeforeTheHeapGrows) {
  const std::string path =
      write_scene("bench_sleeping_bad.toml", "[drop]\ngrains = 1\n[sleep]\ntime = -1\n");
  const auto [out, status] =
      run_sandpile_bench("--sleeping 50 --compare-drops 1 --json --compare-sleep " + path);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("bench_sleeping_bad.toml"), std::string::npos) << out;
  EXPECT_NE(out.find("sleep.time"), std::string::npos) << out;
  EXPECT_EQ(out.find("grains in"), std::string::npos) << out;
  std::remove(path.c_str());
}

}  // namespace
