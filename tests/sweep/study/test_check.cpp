// The read-only side of `sandpile check`: status of runs in an existing store (which stays
// byte-identical), a missing store not created, the cost estimate, and the example studies.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "study_test_support.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/study/study_check.hpp"

namespace sandpile::sweep::testing {

namespace {

const std::string sweep_text = "[sweep]\n\"grain.L_over_r\" = [2.5, 4]\nseeds = [1, 2, 3]\n";

// A store holding the study's first three runs, the first of them done, closed (no WAL left).
void make_store(const std::filesystem::path& db, const Study& study) {
  store::ResultStore rs(db);
  std::vector<store::RunSpec> specs;
  for (std::size_t k = 0; k < 3; ++k) specs.push_back(study.runs[k].spec());
  rs.register_study(study.name, study.text, specs);
  const auto claim = rs.claim_next(study.name, "test", std::chrono::seconds(60));
  ASSERT_TRUE(claim.has_value());
  rs.finish_run({claim->run_id, "test", {}, {}, 1.0, "host", "test"});
}

// The directory's files, except the -wal and -shm files SQLite itself creates for any reader of
// a WAL database (a read-only connection cannot remove them); a -wal must stay empty.
std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto name = e.path().string();
    if (name.ends_with("-wal")) {
      EXPECT_EQ(std::filesystem::file_size(e.path()), 0u) << name;
    }
    if (name.ends_with("-wal") || name.ends_with("-shm")) continue;
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(Check, CountsRunsAlreadyInTheStoreAndLeavesItByteIdentical) {
  TempDir dir;
  const auto study_path = dir.write("shape.toml", inline_study("shape", sweep_text));
  const auto study = load_study(study_path);
  ASSERT_EQ(study.runs.size(), 6u);
  const auto db = dir.file("results.sqlite");
  make_store(db, study);
  const auto bytes = read_bytes(db);
  const auto files = listing(dir.file(""));

  const auto stored = read_stored_status(db, study);
  EXPECT_TRUE(stored.database_exists);
  EXPECT_EQ(stored.status_by_id.size(), 3u);
  EXPECT_EQ(stored.count("done"), 1);
  EXPECT_EQ(stored.count("pending"), 2);
  EXPECT_EQ(stored.status_by_id.at(study.runs[0].id), "done");

  EXPECT_EQ(read_bytes(db), bytes);
  EXPECT_EQ(listing(dir.file("")), files);
}

TEST(Check, AMissingStoreIsReportedAndNotCreated) {
  TempDir dir;
  const auto study = load(inline_study("shape", sweep_text));
  const auto stored = read_stored_status(dir.file("none.sqlite"), study);
  EXPECT_FALSE(stored.database_exists);
  EXPECT_TRUE(stored.status_by_id.empty());
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.sqlite")));
}

TEST(Check, CostGrowsWithTheSquareOfTheGrainCount) {
  const auto s = load(inline_study("c", "[sweep]\n\"drop.grains\" = [10, 20]\n"));
  const auto small = estimate_cost(s.runs[0].scene);
  const auto large = estimate_cost(s.runs[1].scene);
  EXPECT_GT(small.dt_s, 0);
  EXPECT_DOUBLE_EQ(small.dt_s, large.dt_s);
  EXPECT_LT(small.steps_min, small.steps_max);
  EXPECT_DOUBLE_EQ(large.steps_max / small.steps_max, 2.0);
  EXPECT_DOUBLE_EQ(large.disk_steps_max / small.disk_steps_max, (20.0 * 21) / (10.0 * 11));
  // Drop-and-relax with the defaults: max_time 1 s per event, 5 disks per grain.
  EXPECT_NEAR(small.disk_steps_max, 1.0 / small.dt_s * 5 * 55, 1e-6 * small.disk_steps_max);
}

TEST(Check, TheExampleStudiesLoad) {
  const std::string root = SANDPILE_SOURCE_DIR;
  const auto shape = load_study(root + "/studies/examples/shape_small.toml");
  EXPECT_EQ(shape.runs.size(), 6u);  // 2 L/r × 3 seeds
  for (const auto& r : shape.runs) {
    EXPECT_EQ(r.scene.drop.grains, 20);
    EXPECT_EQ(r.scene.model, GrainModel::composite);
  }
  const auto zip = load_study(root + "/studies/examples/size_integrator_zip.toml");
  EXPECT_GT(zip.runs.size(), 0u);
}

// The real command, as a user runs it: the store and the directory stay as they were, for a good
// study and for a broken one.
TEST(Check, TheCommandWritesNothing) {
  TempDir dir;
  const auto study_path = dir.write("shape.toml", inline_study("shape", sweep_text));
  const auto broken_path = dir.write("broken.toml", inline_study("shape", "[sweep]\nmode = 1\n"));
  const auto db = dir.file("results.sqlite");
  make_store(db, load_study(study_path));
  const auto bytes = read_bytes(db);
  const auto files = listing(dir.file(""));
  const auto out = dir.file("out.txt").string();
  const auto run = [&](const std::string& args) {
    return std::system(
        (std::string(SANDPILE_BINARY) + " check " + args + " > " + out + " 2>&1").c_str());
  };
  EXPECT_EQ(run(study_path + " --db " + db.string()), 0) << read_bytes(out);
  EXPECT_NE(read_bytes(out).find("1 of 6 runs done"), std::string::npos) << read_bytes(out);
  EXPECT_EQ(run(study_path + " --db " + db.string() + " --json"), 0) << read_bytes(out);
  EXPECT_NE(read_bytes(out).find("\"done\":1"), std::string::npos) << read_bytes(out);
  EXPECT_NE(run(broken_path + " --db " + db.string()), 0);
  EXPECT_NE(read_bytes(out).find("broken.toml"), std::string::npos) << read_bytes(out);
  std::filesystem::remove(out);
  EXPECT_EQ(read_bytes(db), bytes);
  EXPECT_EQ(listing(dir.file("")), files);
  EXPECT_EQ(run(study_path + " --db " + dir.file("missing.sqlite").string()), 0);
  EXPECT_NE(read_bytes(out).find("does not exist"), std::string::npos) << read_bytes(out);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.sqlite")));
}

}  // namespace sandpile::sweep::testing
