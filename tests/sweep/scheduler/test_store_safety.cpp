// What `run` and `forget` promise about a store: a study `check` refuses, an edited study under
// a stored name, and a study too costly to start are refused with nothing written; `forget`
// removes exactly what it lists, only with --yes; the exit statuses are the documented ones.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "scheduler_test_support.hpp"
#include "sweep/store/sqlite_db.hpp"

namespace sandpile::scheduler::test {
namespace {

struct StoreSafety : ::testing::Test {
  TempDir dir;
  // Four drops a run keep each sweep short.
  std::filesystem::path study = write_file(dir / "small.toml", small_study_text("small", "", 4));
  std::filesystem::path db = dir / "r.sqlite";

  ProcessResult sandpile(std::vector<std::string> args) { return run_sandpile(args, dir); }
  ProcessResult run(const std::filesystem::path& file, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"run", file.string(), "--db", db.string(), "--threads", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return sandpile(args);
  }
  // A store with the whole small study done.
  void fill() {
    const ProcessResult first = run(study);
    ASSERT_EQ(first.exit_code, 0) << first.output;
  }
};

bool has(const ProcessResult& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

std::string with_scene_line(const std::string& line, const std::string& name) {
  std::string text = small_study_text(name, "", 4);
  const std::string anchor = "integrator = \"gear6\"\n";
  return text.replace(text.find(anchor), anchor.size(), anchor + line + "\n");
}

TEST_F(StoreSafety, RunRefusesWhatCheckRefusesAndWritesNothing) {
  fill();
  const auto bytes = file_bytes(db);
  // 1e-3 s is far above the stability bound of these grains.
  const auto unstable = write_file(dir / "unstable.toml", with_scene_line("dt = 1e-3", "small"));
  const ProcessResult check = sandpile({"check", unstable.string(), "--db", db.string()});
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_TRUE(has(check, "unstable.toml")) << check.output;
  EXPECT_TRUE(has(check, "dt")) << check.output;
  const ProcessResult refused = run(unstable);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_TRUE(has(refused, "unstable.toml") && has(refused, "dt")) << refused.output;
  EXPECT_EQ(file_bytes(db), bytes);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs"), 6);
}

TEST_F(StoreSafety, AnEditedStudyUnderAStoredNameIsRefusedSayingWhatChanged) {
  fill();
  const auto bytes = file_bytes(db);
  const auto edited = write_file(dir / "edited.toml", small_study_text("small", "", 5));
  const ProcessResult refused = run(edited);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_TRUE(has(refused, "edited.toml")) << refused.output;
  EXPECT_TRUE(has(refused, "drop.grains 4 → 5")) << refused.output;
  EXPECT_TRUE(has(refused, "sandpile forget")) << refused.output;
  EXPECT_EQ(file_bytes(db), bytes);
  // check says the same, with run's exit status (issue 35), and a comment-only edit is the
  // same study.
  const ProcessResult check = sandpile({"check", edited.string(), "--db", db.string()});
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_TRUE(has(check, "would refuse")) << check.output;
  const auto commented =
      write_file(dir / "commented.toml", "# a new comment\n" + small_study_text("small", "", 4));
  EXPECT_EQ(run(commented).exit_code, 0);
  // A new name keeps both.
  const auto renamed = write_file(dir / "renamed.toml", small_study_text("small5", "", 5));
  const ProcessResult both = run(renamed);
  EXPECT_EQ(both.exit_code, 0) << both.output;
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE study = 'small'"), 6);
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE study = 'small5'"), 6);
}

TEST_F(StoreSafety, RunsRenamedByARevisedEffectRunAgainAndTheOthersStay) {
  // A store from before the friction mend: the round-grain run was stored under the id of
  // model version 9 alone. Its study is the same study; only that run runs again.
  const auto mixed = write_file(dir / "mixed.toml", R"([study]
name = "mixed"
[scene]
effects = ["gravity", "contact", "springs", "platform"]
[drop]
grains = 3
height = 2e-3
max_time = 0.05
[sweep]
mode = "list"
seeds = [1]
[[sweep.set]]
"scene.model" = "composite"
[[sweep.set]]
"scene.model" = "disk"
"scene.effects" = ["gravity", "contact", "friction", "platform"]
)");
  ASSERT_EQ(run(mixed).exit_code, 0);
  const std::string round_id = rows(db, "SELECT id FROM runs WHERE model = 'disk'").at(0);
  const auto composite_rows = rows(db,
                                   "SELECT * FROM drops WHERE run_id IN (SELECT id FROM runs "
                                   "WHERE model = 'composite') ORDER BY \"drop\"");
  {
    store::SqliteDb writer(db, store::OpenMode::read_write);
    writer.exec("PRAGMA foreign_keys = OFF");
    for (const char* table : {"drops", "results", "snapshots", "checkpoints", "study_runs"})
      writer.exec(fmt::format("UPDATE {} SET run_id = 'old' WHERE run_id = '{}'", table, round_id));
    writer.exec(fmt::format("UPDATE runs SET id = 'old' WHERE id = '{}'", round_id));
  }
  const ProcessResult again = run(mixed);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(has(again, "1 run(s) have new ids")) << again.output;
  EXPECT_TRUE(has(again, "friction.2")) << again.output;
  EXPECT_EQ(count(db, fmt::format("SELECT count(*) FROM runs WHERE id = '{}' AND status = 'done'",
                                  round_id)),
            1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE study = 'mixed'"), 2);
  // The old run keeps its rows, listed by no study; the composite run was not run again.
  EXPECT_EQ(count(db, "SELECT count(*) FROM drops WHERE run_id = 'old'"), 3);
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE run_id = 'old'"), 0);
  EXPECT_EQ(rows(db,
                 "SELECT * FROM drops WHERE run_id IN (SELECT id FROM runs WHERE model = "
                 "'composite') ORDER BY \"drop\""),
            composite_rows);
}

TEST_F(StoreSafety, ForgetListsWithoutYesAndRemovesAStudyWithAllItsRowsWithIt) {
  fill();
  const auto bytes = file_bytes(db);
  const ProcessResult dry = sandpile({"forget", db.string(), "--study", "small"});
  EXPECT_EQ(dry.exit_code, 5) << dry.output;
  EXPECT_TRUE(has(dry, "would remove study 'small', 6 run(s)")) << dry.output;
  EXPECT_TRUE(has(dry, "24 drop rows")) << dry.output;
  EXPECT_EQ(file_bytes(db), bytes);

  const ProcessResult missing = sandpile({"forget", db.string(), "--study", "nope", "--yes"});
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_TRUE(has(missing, "no study 'nope'")) << missing.output;

  const ProcessResult done = sandpile({"forget", db.string(), "--study", "small", "--yes"});
  EXPECT_EQ(done.exit_code, 0) << done.output;
  for (const char* table :
       {"studies", "runs", "study_runs", "drops", "results", "snapshots", "checkpoints"}) {
    EXPECT_EQ(count(db, fmt::format("SELECT count(*) FROM {}", table)), 0) << table;
  }
  // Now the edited study may take the name.
  const auto edited = write_file(dir / "edited.toml", small_study_text("small", "", 5));
  EXPECT_EQ(run(edited).exit_code, 0);
  EXPECT_EQ(count(db, "SELECT count(*) FROM drops"), 30);
}

TEST_F(StoreSafety, AForgottenRunRunsAgainBitForBit) {
  fill();
  const StoreContents before = contents(db);
  const std::string id = rows(db, "SELECT id FROM runs ORDER BY id LIMIT 1").at(0);
  const ProcessResult gone = sandpile({"forget", db.string(), "--run", id.substr(0, 8), "--yes"});
  ASSERT_EQ(gone.exit_code, 0) << gone.output;
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs"), 5);
  EXPECT_EQ(count(db, fmt::format("SELECT count(*) FROM drops WHERE run_id = '{}'", id)), 0);
  const ProcessResult again = run(study);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(first_difference(before, contents(db)), "");
}

TEST_F(StoreSafety, UsageErrorsExitTwoAndNameTheUnknownArgument) {
  const ProcessResult unknown = sandpile({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_TRUE(has(unknown, "unknown subcommand 'frobnicate'")) << unknown.output;
  const ProcessResult option = sandpile({"run", study.string(), "--dbb", db.string()});
  EXPECT_EQ(option.exit_code, 2) << option.output;
  EXPECT_TRUE(has(option, "--dbb")) << option.output;
  EXPECT_FALSE(has(option, "--db is required")) << option.output;
  const ProcessResult required = sandpile({"run", study.string()});
  EXPECT_EQ(required.exit_code, 2) << required.output;
  EXPECT_TRUE(has(required, "--db")) << required.output;
  const ProcessResult shard =
      sandpile({"run", study.string(), "--db", db.string(), "--shard", "3"});
  EXPECT_EQ(shard.exit_code, 2) << shard.output;
  EXPECT_FALSE(std::filesystem::exists(db));
  const ProcessResult help = sandpile({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(has(help, "Exit status")) << help.output;
}

TEST_F(StoreSafety, RunExitsFourWhenAnotherProcessHoldsARun) {
  fill();
  {
    // A live lease of another host: this process may not take the run over.
    store::SqliteDb writer(db, store::OpenMode::read_write);
    writer.exec(
        "UPDATE runs SET status = 'running', lease_owner = 'elsewhere.example:1:w0', "
        "lease_expires = unixepoch() + 3600 WHERE id = (SELECT min(id) FROM runs)");
  }
  const ProcessResult r = run(study);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_TRUE(has(r, "1 running in another process")) << r.output;
}

TEST_F(StoreSafety, AnAbsurdStepIsWarnedAboutByCheckAndRefusedByRunWithoutForce) {
  fill();
  const auto bytes = file_bytes(db);
  const auto absurd = write_file(
      dir / "absurd.toml", small_study_text("absurd", "", 4) + "\n[material]\ngamma = 1e12\n");
  const ProcessResult check = sandpile({"check", absurd.string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(has(check, "warning: ") && has(check, "absurd.toml")) << check.output;
  EXPECT_TRUE(has(check, "gamma")) << check.output;
  EXPECT_TRUE(has(check, "asks for --force")) << check.output;
  const ProcessResult refused = run(absurd);
  EXPECT_EQ(refused.exit_code, 5) << refused.output;
  EXPECT_TRUE(has(refused, "--force")) << refused.output;
  EXPECT_EQ(file_bytes(db), bytes);
  const auto fresh = dir / "fresh.sqlite";
  const ProcessResult none =
      sandpile({"run", absurd.string(), "--db", fresh.string(), "--threads", "1"});
  EXPECT_EQ(none.exit_code, 5) << none.output;
  EXPECT_FALSE(std::filesystem::exists(fresh));
}

TEST_F(StoreSafety, CheckAndRunPrintAWallTimeEstimate) {
  // Ten drops a run: enough engine time in the store for its own rate.
  const auto ten = write_file(dir / "ten.toml", small_study_text("ten"));
  const ProcessResult check = sandpile({"check", ten.string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(has(check, "one core: ")) << check.output;
  EXPECT_TRUE(has(check, "disk-steps/s")) << check.output;
  const ProcessResult r = run(ten);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r, "6 run(s) to run, estimated ")) << r.output;
  // With runs done, the rate is the lower of theirs and the calibration's (cost_guard.hpp).
  const auto more = write_file(dir / "more.toml", small_study_text("more", "", 11));
  const ProcessResult from_store = sandpile({"check", more.string(), "--db", db.string()});
  EXPECT_TRUE(has(from_store, "done run(s) in") || has(from_store, "measured on this build"))
      << from_store.output;
}

}  // namespace
}  // namespace sandpile::scheduler::test
