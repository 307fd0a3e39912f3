// `sandpile simulate`'s outputs as other programs read them, and the options it refuses instead
// of ignoring: each refusal is a usage error that names the option and the scene file, and
// writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

const std::string two_disks = "'" + source_file("studies/scenes/two_disks.toml") + "'";

// pile_small.toml's 30 composite grains cut to `grains`, each drop capped at 50 ms.
std::filesystem::path small_pile(const std::filesystem::path& dir) {
  std::string text = read_file(source_file("studies/scenes/pile_small.toml"));
  text.replace(text.find("grains = 30"), 11, "grains = 4\nheight = 2e-3\nmax_time = 0.05");
  write_file(dir / "pile.toml", text);
  return dir / "pile.toml";
}

TEST(SimulateOutputs, RefusesAPerDropCsvForExplicitBodies) {
  const auto dir = test_dir();
  const Ran r = run_in(dir, "simulate " + two_disks + " -o x.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("two_disks.toml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--trajectory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));
}

TEST(SimulateOutputs, RefusesATrajectoryForDropAndRelax) {
  const auto dir = test_dir();
  const auto pile = small_pile(dir);
  const Ran r = run_in(dir, "simulate pile.toml --trajectory t.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--trajectory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pile.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  EXPECT_TRUE(r.out.empty()) << "no records before the refusal: " << r.out;
}

TEST(SimulateOutputs, RefusesGrainsAndSeriesForExplicitBodies) {
  const auto dir = test_dir();
  for (const std::string option : {"--grains 3", "--snapshot-every 2 --vtk v"}) {
    const Ran r = run_in(dir, "simulate " + two_disks + " " + option);
    EXPECT_NE(r.status, 0) << option;
    EXPECT_NE(r.err.find(option.substr(0, option.find(' '))), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "v_d000000.vtp"));
}

TEST(SimulateOutputs, ANegativeGrainCountGetsItsRangeNotDblMax) {
  const auto dir = test_dir();
  const Ran r = run_in(dir, "simulate " + two_disks + " --grains -3");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("an integer from 1 to 100000000, got -3"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("1797693134862315"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
}

TEST(SimulateOutputs, CsvStartsWithItsHeaderInAFolderMadeForIt) {
  const auto dir = test_dir();
  small_pile(dir);
  const Ran r = run_in(dir, "simulate pile.toml -q -o out/today/drops.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read_file(dir / "out/today/drops.csv");
  EXPECT_EQ(csv.rfind("drop,grains_in_heap,", 0), 0u) << csv.substr(0, 200);
  EXPECT_EQ(csv.find('#'), std::string::npos);
  std::size_t lines = 0;
  for (const char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 4u);  // header and one row per drop
}

TEST(SimulateOutputs, DumpsHoldOneFrameAtEachSnapshotDrop) {
  const auto dir = test_dir();
  small_pile(dir);
  const Ran r = run_in(dir,
                       "simulate pile.toml -q -o drops.csv --snapshot-every 2 --dump d/pile.dump "
                       "--vtk v/pile");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string dump = read_file(dir / "d/pile.dump");
  // Frames at drops 2 and 4 (the last, written once).
  EXPECT_EQ(dump.rfind("ITEM: TIMESTEP\n2\n", 0), 0u) << dump.substr(0, 100);
  EXPECT_NE(dump.find("ITEM: TIMESTEP\n4\n"), std::string::npos);
  std::size_t frames = 0;
  for (auto at = dump.find("ITEM: TIMESTEP"); at != std::string::npos;
       at = dump.find("ITEM: TIMESTEP", at + 1))
    ++frames;
  EXPECT_EQ(frames, 2u);
  EXPECT_TRUE(std::filesystem::exists(dir / "v/pile_d000004.vtp"));

  const Ran xyz = run_in(dir, "simulate pile.toml -q -o drops.csv --dump pile.xyz");
  ASSERT_EQ(xyz.status, 0) << xyz.err;
  EXPECT_NE(read_file(dir / "pile.xyz").find("\nProperties=species:S:1:pos:R:3:"),
            std::string::npos);
}

TEST(SimulateOutputs, AnUnknownDumpExtensionIsRefusedBeforeRunning) {
  const auto dir = test_dir();
  small_pile(dir);
  const Ran r = run_in(dir, "simulate pile.toml -o drops.csv --dump pile.txt");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--dump"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".xyz"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "drops.csv"));
}

TEST(SimulateOutputs, HelpShowsDefaults) {
  const Ran r = run_in(test_dir(), "simulate --help");
  EXPECT_EQ(r.status, 0);
  // --every 100 and --width 1200 are defaults a user can only guess otherwise.
  const auto every = r.out.find("--every");
  ASSERT_NE(every, std::string::npos) << r.out;
  const std::string line = r.out.substr(every, r.out.find('\n', every) - every);
  EXPECT_NE(line.find("100"), std::string::npos) << line;
  EXPECT_NE(r.out.find("1200"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sandpile::cli::testing
