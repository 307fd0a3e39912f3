// The smaller refusals of issue 35, item 9: a study name of blanks or with control characters,
// an effect named twice, a Slurm time limit that is none, are refused by name with what was
// expected; nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

TEST(SmallRefusals, AStudyNameOfBlanksOrWithControlCharactersIsRefused) {
  const auto dir = test_dir();
  for (const std::string name : {"   ", "a\\tb", "line\\nbreak", "\\u001b[31mred"}) {
    std::string study = tiny_study("x");
    study.replace(study.find("\"x\""), 3, "\"" + name + "\"");
    write_file(dir / "named.toml", study);
    for (const std::string command : {"check named.toml", "run named.toml --db r.sqlite -q"}) {
      const Ran r = run_in(dir, command);
      EXPECT_EQ(r.status, 1) << name << ", " << command << ": " << r.err;
      EXPECT_TRUE(has(r.err, "named.toml")) << r.err;
      EXPECT_TRUE(has(r.err, "key 'study.name'")) << r.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
}

TEST(SmallRefusals, ARepeatedEffectIsRefusedNotGivenNewRunIds) {
  const auto dir = test_dir();
  std::string study = tiny_study("twice");
  study.replace(study.find("\"platform\"]"), 11, "\"platform\", \"platform\"]");
  write_file(dir / "twice.toml", study);
  const Ran r = run_in(dir, "check twice.toml");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "twice.toml")) << r.err;
  EXPECT_TRUE(has(r.err, "key 'scene.effects'")) << r.err;
  EXPECT_TRUE(has(r.err, "\"platform\" twice")) << r.err;
}

TEST(SmallRefusals, ASlurmTimeLimitMustBeOne) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  for (const std::string time : {"garbage", "1:2:3:4", "-5", "2h"}) {
    const Ran r = run_in(dir, "submit tiny.toml --db r.sqlite --dry-run --time " + time);
    EXPECT_EQ(r.status, 2) << time << ": " << r.err;
    EXPECT_TRUE(has(r.err, "--time")) << r.err;
    EXPECT_TRUE(has(r.err, "a Slurm time limit")) << r.err;
  }
  for (const std::string time : {"90", "1:30:00", "2-12", "1-00:30:00"}) {
    const Ran r = run_in(dir, "submit tiny.toml --db r.sqlite --dry-run --time " + time);
    EXPECT_FALSE(has(r.err, "a Slurm time limit")) << time << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
}

}  // namespace
}  // namespace sandpile::cli::testing
