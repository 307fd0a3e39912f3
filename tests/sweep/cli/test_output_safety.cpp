// No output may be an input, and every write is checked (issue 35, items 1 and 2): a command
// refuses to write over a file it reads or over any SQLite store without --force, replaces a
// file only once the new one is complete, and a write that fails (standard output included)
// ends the command with exit 1, the path and the system's reason, leaving nothing beside.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <set>
#include <string>

#include "cli_process.hpp"
#include "sweep/store/sqlite_db.hpp"

namespace sandpile::cli::testing {
namespace {

// The names in dir, so that a temporary or .partial file left behind shows; not run_shell's
// stdout.txt and stderr.txt, nor the -wal and -shm files SQLite keeps beside a store it read.
std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "stdout.txt" || name == "stderr.txt" || name.ends_with(".sqlite-wal") ||
        name.ends_with(".sqlite-shm"))
      continue;
    names.insert(name);
  }
  return names;
}

// A store with two done runs of a tiny study, and its bytes.
struct Filled {
  std::filesystem::path dir;
  std::string bytes;
};

Filled filled_store() {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny", 2));
  const Ran run = run_in(dir, "run tiny.toml --db r.sqlite --threads 1 -q");
  EXPECT_EQ(run.status, 0) << run.err;
  return {dir, read_file(dir / "r.sqlite")};
}

// pile_small.toml cut to 6 grains of short drops: a CSV of a few KiB.
void small_scene(const std::filesystem::path& dir) {
  std::string text = read_file(source_file("studies/scenes/pile_small.toml"));
  text.replace(text.find("grains = 30"), 11, "grains = 6\nheight = 2e-3\nmax_time = 0.05");
  write_file(dir / "pile.toml", text);
}

TEST(OutputSafety, ExportRefusesToWriteOverItsOwnStore) {
  const Filled f = filled_store();
  const Ran r = run_in(f.dir, "export r.sqlite drops -o r.sqlite");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "-o 'r.sqlite'")) << r.err;
  EXPECT_TRUE(has(r.err, "--force")) << r.err;
  EXPECT_EQ(read_file(f.dir / "r.sqlite"), f.bytes);
}

TEST(OutputSafety, ExportRefusesAnotherStoreAndALinkToItsStore) {
  const Filled f = filled_store();
  std::filesystem::copy_file(f.dir / "r.sqlite", f.dir / "other.sqlite");
  std::filesystem::create_symlink("r.sqlite", f.dir / "link.csv");
  for (const std::string target : {"other.sqlite", "link.csv"}) {
    const Ran r = run_in(f.dir, "export r.sqlite drops -o " + target);
    EXPECT_EQ(r.status, 1) << target << ": " << r.err;
    EXPECT_TRUE(has(r.err, "'" + target + "'")) << r.err;
    EXPECT_TRUE(has(r.err, "nothing was written")) << r.err;
  }
  EXPECT_EQ(read_file(f.dir / "r.sqlite"), f.bytes);
  EXPECT_EQ(read_file(f.dir / "other.sqlite"), f.bytes);
}

TEST(OutputSafety, ForceWritesOverAStoreAtOnceNotHalfway) {
  const Filled f = filled_store();
  std::filesystem::copy_file(f.dir / "r.sqlite", f.dir / "old.sqlite");
  const Ran r = run_in(f.dir, "export r.sqlite runs -o old.sqlite --force");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(f.dir / "old.sqlite").rfind("id,study,", 0), 0u);
  EXPECT_EQ(read_file(f.dir / "r.sqlite"), f.bytes);
}

TEST(OutputSafety, SimulateRefusesToWriteOverItsSceneFile) {
  const auto dir = test_dir();
  small_scene(dir);
  const std::string scene = read_file(dir / "pile.toml");
  std::filesystem::create_symlink("pile.toml", dir / "frames.dump");
  for (const std::string option : {"-o pile.toml", "-o ./pile.toml", "--dump frames.dump"}) {
    const Ran r = run_in(dir, "simulate pile.toml -q " + option);
    EXPECT_NE(r.status, 0) << option;
    EXPECT_TRUE(has(r.err, "pile.toml")) << r.err;
    EXPECT_EQ(read_file(dir / "pile.toml"), scene) << option;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(OutputSafety, APictureOfAnUnknownFormatIsRefusedBeforeTheSimulation) {
  const auto dir = test_dir();
  small_scene(dir);
  const Ran r = run_in(dir, "simulate pile.toml -q --snapshot x.jpg");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--snapshot") && has(r.err, "x.jpg") && has(r.err, ".png")) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no drop before the refusal: " << r.out;
}

TEST(OutputSafety, AFailedExportLeavesTheOldFileAndNothingBesideIt) {
  const Filled f = filled_store();
  write_file(f.dir / "out.csv", "the old contents\n");
  const auto before = listing(f.dir);
  const Ran r = run_in(f.dir, "export r.sqlite no_such_table -o out.csv");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "no_such_table")) << r.err;
  EXPECT_EQ(read_file(f.dir / "out.csv"), "the old contents\n");
  EXPECT_EQ(listing(f.dir), before);
}

// `sandpile args` where no file may grow beyond 1 KiB: RLIMIT_FSIZE makes a write fail as a full
// disk does, with EFBIG instead of ENOSPC; SIGXFSZ is ignored so that the write returns its
// error instead of killing the process. The messages on stderr stay well under the limit.
std::string limited(const std::string& args) {
  return "( trap '' XFSZ; ulimit -f 1; '" + std::string(SANDPILE_BINARY) + "' " + args + " )";
}

TEST(OutputSafety, AWriteThatFailsMidFileExitsOneWithThePathAndTheReason) {
  const Filled f = filled_store();
  write_file(f.dir / "out.csv", "the old contents\n");
  // Read in rollback-journal mode: SQLite's 32 KiB -shm index of a WAL store could not be made
  // under the limit.
  std::filesystem::copy_file(f.dir / "r.sqlite", f.dir / "plain.sqlite");
  store::SqliteDb(f.dir / "plain.sqlite", store::OpenMode::read_write)
      .exec("PRAGMA journal_mode=DELETE");
  const std::string plain = read_file(f.dir / "plain.sqlite");
  const auto before = listing(f.dir);
  ASSERT_GT(run_in(f.dir, "export plain.sqlite drops").out.size(), 1024u);
  const Ran r = run_shell(f.dir, limited("export plain.sqlite drops -o out.csv"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "cannot write 'out.csv'")) << r.err;
  EXPECT_TRUE(has(r.err, "File too large")) << r.err;
  EXPECT_EQ(read_file(f.dir / "out.csv"), "the old contents\n");
  EXPECT_EQ(listing(f.dir), before);
  EXPECT_EQ(read_file(f.dir / "plain.sqlite"), plain);
}

TEST(OutputSafety, ADeviceOrAPipeIsWrittenInPlace) {
  // -o /dev/null and a named pipe hold no file to lose: written directly, not refused.
  const auto dir = test_dir();
  small_scene(dir);
  const Ran null = run_in(dir, "simulate pile.toml -q -o /dev/null");
  EXPECT_EQ(null.status, 0) << null.err;
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  const Ran piped = run_shell(dir, "( cat pipe > copy.csv & '" + std::string(SANDPILE_BINARY) +
                                       "' simulate pile.toml -q -o pipe; wait )");
  EXPECT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(read_file(dir / "copy.csv").rfind("drop,grains_in_heap", 0), 0u);
}

TEST(OutputSafety, SimulateToAFullFileSystemExitsOne) {
  const auto dir = test_dir();
  small_scene(dir);
  const auto before = listing(dir);
  const Ran r = run_shell(dir, limited("simulate pile.toml -q -o drops.csv"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "cannot write 'drops.csv'")) << r.err;
  EXPECT_EQ(listing(dir), before);  // neither drops.csv nor a temporary file
}

TEST(OutputSafety, AFullStandardOutputIsAnErrorForEveryCommand) {
  const Filled f = filled_store();
  small_scene(f.dir);
  for (const std::string command :
       {"export r.sqlite drops", "query r.sqlite 'SELECT * FROM drops'", "check tiny.toml",
        "status r.sqlite --json", "simulate pile.toml -q"}) {
    // In a subshell, so that its redirection of stdout wins over run_shell's.
    const Ran r =
        run_shell(f.dir, "( '" + std::string(SANDPILE_BINARY) + "' " + command + " > /dev/full )");
    EXPECT_EQ(r.status, 1) << command << ": " << r.err;
    EXPECT_TRUE(has(r.err, "standard output")) << command << ": " << r.err;
    EXPECT_TRUE(has(r.err, "No space left on device")) << command << ": " << r.err;
  }
  EXPECT_EQ(read_file(f.dir / "r.sqlite"), f.bytes);
}

}  // namespace
}  // namespace sandpile::cli::testing
