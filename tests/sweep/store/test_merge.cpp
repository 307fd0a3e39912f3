// Merging shard files: the result equals a single-process store, a second merge changes
// nothing, and contradicting results for the same run are refused.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "store_test_support.hpp"
#include "sweep/store/merge.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::store {
namespace {

using std::chrono::seconds;
using testing::fixed_now;
using ::testing::HasSubstr;
using testing::TempDir;

constexpr int run_count = 8;

// What a scheduler would write for run `seed`: deterministic in the run, whatever the file.
void finish(ResultStore& store, const Claim& claim, std::string_view owner, int salt = -1) {
  const auto drops = testing::sample_drops(12, salt < 0 ? static_cast<int>(claim.seed) : salt);
  const auto results = testing::sample_results(28.0 + static_cast<double>(claim.seed));
  store.save_snapshot(claim.run_id, testing::sample_snapshot(6, 5 + static_cast<int>(claim.seed)),
                      fixed_now);
  store.finish_run({claim.run_id, std::string(owner), drops, results, 3.0, "node", "v1"},
                   fixed_now);
}

// Registers the whole study and runs the share of it (all of it for Shard{0, 1}).
void run_share(const std::filesystem::path& path, Shard shard) {
  ResultStore store(path);
  store.register_study("shape", "[study]\nname = \"shape\"\n", testing::sample_runs(run_count),
                       fixed_now);
  store.save_analysis({"shape-summary", "shape_value", "{}", "[]", R"({"S":0.9})"}, fixed_now);
  const std::string owner = fmt::format("shard-{}", shard.index);
  while (auto claim = store.claim_next("shape", owner, seconds(60), fixed_now, shard)) {
    finish(store, *claim, owner);
  }
}

// Every table, row by row, as CSV.
std::string dump(const std::filesystem::path& path) {
  SqliteDb db = open_store_read_only(path);
  std::ostringstream out;
  for (const char* sql :
       {"SELECT * FROM studies ORDER BY name", "SELECT * FROM runs ORDER BY id",
        "SELECT * FROM study_runs ORDER BY study, run_id",
        "SELECT * FROM drops ORDER BY run_id, \"drop\"", "SELECT * FROM results ORDER BY 1, 2",
        "SELECT * FROM checkpoints ORDER BY run_id", "SELECT * FROM snapshots ORDER BY 1, 2",
        "SELECT * FROM analyses ORDER BY key"}) {
    write_query(db, sql, OutputFormat::csv, out);
  }
  return out.str();
}

TEST(Merge, ShardsMergeToTheSingleProcessStoreAndASecondMergeChangesNothing) {
  TempDir dir;
  run_share(dir.file("single.sqlite"), {0, 1});
  std::vector<std::filesystem::path> shards{dir.file("shard-0.sqlite"), dir.file("shard-1.sqlite"),
                                            dir.file("shard-2.sqlite")};
  for (std::int64_t i = 0; i < 3; ++i) run_share(shards[i], {i, 3});
  const auto out = dir.file("merged.sqlite");
  const MergeStats first = merge_shards(out, shards);
  EXPECT_EQ(first.shards, 3);
  EXPECT_EQ(first.runs_added, run_count);
  EXPECT_EQ(first.runs_finished, run_count);
  const std::string single = dump(dir.file("single.sqlite"));
  ASSERT_NE(single.find("\nrun-007,12,"), std::string::npos) << "the last run has no drops";
  EXPECT_EQ(dump(out), single);

  const std::vector<std::string> shard_bytes{testing::read_bytes(shards[0]),
                                             testing::read_bytes(shards[1])};
  const MergeStats again = merge_shards(out, std::span(shards).first(2));
  EXPECT_EQ(again.runs_added, 0);
  EXPECT_EQ(again.runs_finished, 0);
  EXPECT_EQ(dump(out), single);
  EXPECT_EQ(testing::read_bytes(shards[0]), shard_bytes[0]) << "merge wrote to a shard";
  EXPECT_EQ(testing::read_bytes(shards[1]), shard_bytes[1]);
}

TEST(Merge, SameRunDoneWithDifferentRowsIsAConflict) {
  TempDir dir;
  const auto a = dir.file("a.sqlite");
  const auto b = dir.file("b.sqlite");
  run_share(a, {0, 2});
  {
    ResultStore store(b);
    store.register_study("shape", "text", testing::sample_runs(run_count), fixed_now);
    const auto claim = store.claim_next("shape", "b", seconds(60), fixed_now, {0, 2});
    finish(store, *claim, "b", 99);  // run-000 with other drops than in a
    const auto other = store.claim_next("shape", "b", seconds(60), fixed_now, {1, 2});
    finish(store, *other, "b");
  }
  const auto out = dir.file("out.sqlite");
  const std::vector<std::filesystem::path> shards{a, b};
  try {
    merge_shards(out, shards);
    FAIL() << "conflicting shards merged";
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr("run-000"));
    EXPECT_THAT(error.what(), HasSubstr(b.string()));
  }
  // Shard a is merged, shard b not at all (not even its run-001).
  ResultStore merged(out);
  EXPECT_EQ(merged.count_by_status("shape"), (StatusCounts{4, 0, 4, 0}));
  EXPECT_TRUE(
      testing::same_record(merged.load_drops("run-000")[3], testing::sample_drops(12, 0)[3]));
}

TEST(Merge, WallClockTimesAreNotConflicts) {
  TempDir dir;
  const auto a = dir.file("a.sqlite");
  const auto b = dir.file("b.sqlite");
  run_share(a, {0, 1});
  {
    ResultStore store(b);
    store.register_study("shape", "text", testing::sample_runs(1), fixed_now);
    const auto claim = store.claim_next("shape", "b", seconds(60), fixed_now);
    auto drops = testing::sample_drops(12, 0);
    for (DropRecord& record : drops) record.wall_s *= 1.5;  // a slower machine
    const auto results = testing::sample_results(28.0);
    store.save_snapshot(claim->run_id, testing::sample_snapshot(6, 5), fixed_now);
    store.finish_run({claim->run_id, "b", drops, results, 9.0, "slow-node", "v1"}, fixed_now);
  }
  const std::vector<std::filesystem::path> shards{a, b};
  EXPECT_NO_THROW(merge_shards(dir.file("out.sqlite"), shards));
}

TEST(Merge, UnfinishedRunArrivesPendingWithItsCheckpointAndFurthestStateWins) {
  TempDir dir;
  const auto a = dir.file("a.sqlite");
  const auto b = dir.file("b.sqlite");
  const std::vector<std::byte> state{std::byte{7}, std::byte{8}};
  {
    ResultStore store(a);
    store.register_study("shape", "text", testing::sample_runs(3), fixed_now);
    const auto interrupted = store.claim_next("shape", "a", seconds(60), fixed_now);
    store.save_checkpoint(interrupted->run_id, "a", 40, state, fixed_now);  // then killed
    const auto failing = store.claim_next("shape", "a", seconds(60), fixed_now);
    store.fail_run(failing->run_id, "a", "unstable", fixed_now);
  }
  {
    ResultStore store(b);
    store.register_study("shape", "text", testing::sample_runs(3), fixed_now);
    store.claim_next("shape", "b", seconds(60), fixed_now);  // run-000, left running
    const auto second = store.claim_next("shape", "b", seconds(60), fixed_now);
    finish(store, *second, "b");  // run-001 done here, failed in a
  }
  const auto out = dir.file("out.sqlite");
  const std::vector<std::filesystem::path> shards{a, b};
  const MergeStats stats = merge_shards(out, shards);
  EXPECT_EQ(stats.runs_failed, 1);
  EXPECT_EQ(stats.runs_finished, 1);
  ResultStore merged(out);
  const auto runs = merged.list_runs("shape");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].status, RunStatus::pending);
  EXPECT_FALSE(runs[0].lease_owner);
  EXPECT_EQ(runs[1].status, RunStatus::done);
  EXPECT_EQ(runs[2].status, RunStatus::pending);
  const auto checkpoint = merged.load_checkpoint("run-000");
  ASSERT_TRUE(checkpoint);
  EXPECT_EQ(checkpoint->drop, 40);
  EXPECT_EQ(checkpoint->state, state);
  EXPECT_EQ(merged.load_drops("run-001").size(), 12u);
  EXPECT_EQ(merged.claim_next("shape", "out", seconds(60), fixed_now)->run_id, "run-000");
}

TEST(Merge, BadShardsAreRefusedBeforeAnythingIsMerged) {
  TempDir dir;
  const auto good = dir.file("good.sqlite");
  run_share(good, {0, 1});
  const auto foreign = dir.file("foreign.sqlite");
  {
    SqliteDb db(foreign, OpenMode::read_write_create);
    db.exec("CREATE TABLE t (x)");
  }
  const auto out = dir.file("out.sqlite");
  const std::vector<std::filesystem::path> shards{good, foreign};
  EXPECT_THROW(merge_shards(out, shards), StoreError);
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::vector<std::filesystem::path> itself{good};
  EXPECT_THROW(merge_shards(good, itself), StoreError);
}

}  // namespace
}  // namespace sandpile::store

namespace sandpile::store {
namespace {

TEST(Merge, AnotherVersionOfAStudyUnderTheSameNameIsRefused) {
  TempDir dir;
  const auto out = dir.file("out.sqlite"), other = dir.file("other.sqlite");
  run_share(out, Shard{0, 1});
  {
    // The same name over other runs: the ids of runs 4-7 at positions 0-3.
    ResultStore store(other);
    const auto runs = testing::sample_runs(run_count);
    store.register_study("shape", "[study]\nname = \"shape\"\n", std::span(runs).subspan(4),
                         fixed_now);
  }
  const std::string before = dump(out);
  try {
    merge_shards(out, std::vector<std::filesystem::path>{other});
    ADD_FAILURE() << "merged another version of the study";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another version of the study"));
    EXPECT_THAT(e.what(), HasSubstr("other.sqlite"));
  }
  EXPECT_EQ(dump(out), before);
}

}  // namespace
}  // namespace sandpile::store
