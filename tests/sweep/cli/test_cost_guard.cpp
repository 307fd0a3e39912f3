// One cost guard (issue 35, item 4): `check` and `run` weigh the same runs at the same rate and
// agree on whether `run` asks for --force; a rate from the environment must be a finite number
// > 0, the whole of its text, or both refuse it by the variable's name and write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

TEST(CostGuard, ARateFromTheEnvironmentMustMeanARate) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  const std::string study = read_file(dir / "tiny.toml");
  for (const std::string value : {"garbage", "0", "-5", "nan", "inf", "3e7x", "1e400"}) {
    const std::string env = "SANDPILE_DISK_STEPS_PER_S='" + value + "'";
    for (const std::string command : {"check tiny.toml", "run tiny.toml --db r.sqlite -q"}) {
      const Ran r = run_in(dir, command, env);
      EXPECT_EQ(r.status, 1) << value << ", " << command << ": " << r.err;
      EXPECT_TRUE(has(r.err, "SANDPILE_DISK_STEPS_PER_S='" + value + "'")) << r.err;
      EXPECT_TRUE(has(r.err, "a finite number")) << r.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
  EXPECT_EQ(read_file(dir / "tiny.toml"), study);
  const Ran fine = run_in(dir, "check tiny.toml --json", "SANDPILE_DISK_STEPS_PER_S=2.5e7");
  ASSERT_EQ(fine.status, 0) << fine.err;
  EXPECT_EQ(nlohmann::json::parse(fine.out)["disk_steps_per_s"]["value"], 2.5e7);
}

// With done runs in the store, `check --db` and `run` print the same rate from the same source,
// and an absurd step that `check` says needs --force is refused by `run` without it.
TEST(CostGuard, CheckAndRunWeighAlike) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q").status, 0);
  // Six grains at dt = 7e-14 s: about three weeks of one core.
  std::string absurd = tiny_study("absurd", 2) + "[material]\ngamma = 1e12\n";
  absurd.replace(absurd.find("grains = 2"), 10, "grains = 6");
  write_file(dir / "absurd.toml", absurd);
  const std::string bytes = read_file(dir / "r.sqlite");

  const Ran check = run_in(dir, "check absurd.toml --db r.sqlite --json");
  ASSERT_EQ(check.status, 0) << check.err;
  const auto report = nlohmann::json::parse(check.out);
  EXPECT_EQ(report["run_needs_force"], true) << check.out;
  const std::string source = report["disk_steps_per_s"]["source"];

  const Ran run = run_in(dir, "run absurd.toml --db r.sqlite --threads 1");
  EXPECT_EQ(run.status, 5) << run.err;
  EXPECT_TRUE(has(run.err, source)) << "check: " << source << "\nrun: " << run.err;
  EXPECT_TRUE(has(run.err, "--force")) << run.err;
  EXPECT_EQ(read_file(dir / "r.sqlite"), bytes);
}

// A study edited under its stored name: `run` refuses it before printing any estimate, and
// `check`, which shows what run would do, exits 1 with it.
TEST(CostGuard, AChangedStudyIsRefusedBeforeAnyEstimate) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q").status, 0);
  const std::string bytes = read_file(dir / "r.sqlite");
  std::string edited = tiny_study("tiny");
  edited.replace(edited.find("L_over_r = 4"), 12, "L_over_r = 3");
  write_file(dir / "tiny.toml", edited);
  const Ran run = run_in(dir, "run tiny.toml --db r.sqlite");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_FALSE(has(run.err, "estimated")) << run.err;
  EXPECT_TRUE(has(run.err, "L_over_r")) << run.err;
  const Ran check = run_in(dir, "check tiny.toml --db r.sqlite");
  EXPECT_EQ(check.status, 1) << check.out << check.err;
  EXPECT_TRUE(has(check.out, "would refuse")) << check.out;
  EXPECT_EQ(read_file(dir / "r.sqlite"), bytes);
}

}  // namespace
}  // namespace sandpile::cli::testing
