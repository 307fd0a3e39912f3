// Numbers kept to their meaning (issue 35, item 5): an integer beyond its range is refused, not
// clamped to 2^63 - 1; a scene file's caps hold on the command line too; a scene's times are
// checked against each other and against its time step before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

const std::string pile_scene = "'" + source_file("studies/scenes/pile_small.toml") + "'";

TEST(NumberLimits, IntegersBeyondTheirRangeAreRefusedNotClamped) {
  const auto dir = test_dir();
  struct Case {
    std::string args, option, expected;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"simulate " + pile_scene + " --grains 99999999999999999999", "--grains",
            "an integer from 1 to 100000000, got 99999999999999999999"},
           {"simulate " + pile_scene + " --grains 200000000", "--grains",
            "an integer from 1 to 100000000, got 200000000"},
           {"simulate " + pile_scene + " --threads 100000", "--threads", "got 100000"},
           {"snapshot x.sqlite --run a --drop 99999999999999999999", "--drop",
            "an integer ≥ 0, got 99999999999999999999"},
           {"bench --disks 1000000000000", "--disks", "got 1000000000000"},
           {"run x.toml --db r.sqlite --checkpoint-every 1e3", "--checkpoint-every", "got 1e3"},
       }) {
    write_file(dir / "x.sqlite", "");
    const Ran r = run_in(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.option)) << c.args << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.expected)) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
}

// A settle window as long as the cap of every drop: no drop could ever settle.
TEST(NumberLimits, ASettleWindowNotShorterThanTheCapIsRefusedByCheckAndRun) {
  const auto dir = test_dir();
  std::string study = tiny_study("slow");
  study.replace(study.find("max_time = 0.05"), 15, "max_time = 1\nsettle_window = 5");
  write_file(dir / "slow.toml", study);
  for (const std::string command : {"check slow.toml", "run slow.toml --db r.sqlite -q"}) {
    const Ran r = run_in(dir, command);
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_TRUE(has(r.err, "slow.toml")) << r.err;
    EXPECT_TRUE(has(r.err, "key 'drop.settle_window'")) << r.err;
    EXPECT_TRUE(has(r.err, "drop.max_time = 1 s")) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
}

TEST(NumberLimits, AnExplicitRunTooLongOrTooShortForItsStepIsRefused) {
  const auto dir = test_dir();
  const std::string two_disks = read_file(source_file("studies/scenes/two_disks.toml"));
  ASSERT_TRUE(has(two_disks, "until = ")) << two_disks;
  for (const std::string until : {"1e14", "1e-12"}) {
    std::string scene = two_disks;
    const auto at = scene.find("until = ");
    scene.replace(at, scene.find('\n', at) - at, "until = " + until);
    write_file(dir / "s.toml", scene);
    const Ran r = run_in(dir, "simulate s.toml -q --trajectory t.csv");
    EXPECT_EQ(r.status, 1) << until << ": " << r.err;
    EXPECT_TRUE(has(r.err, "s.toml")) << r.err;
    EXPECT_TRUE(has(r.err, "key 'run.until'")) << r.err;
    EXPECT_TRUE(has(r.err, "time step")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  }
}

TEST(NumberLimits, RunStartsNoMoreWorkersThanRuns) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  const Ran r = run_in(dir, "run tiny.toml --db r.sqlite -q --threads 4096 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"workers\":2")) << r.out;
}

}  // namespace
}  // namespace sandpile::cli::testing
