// The scheduler's operations: registration, leases, the atomic finish, failures and retries,
// checkpoints, snapshots and the read-backs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "store_test_support.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store {
namespace {

using std::chrono::seconds;
using testing::fixed_now;
using ::testing::HasSubstr;
using testing::TempDir;

std::int64_t count(ResultStore& store, std::string_view sql) {
  Statement statement = store.db().prepare(sql);
  EXPECT_TRUE(statement.step());
  return statement.column_int(0);
}

class ResultStoreTest : public ::testing::Test {
 protected:
  ResultStoreTest() : store_(dir_.file("results.sqlite")) {
    store_.register_study("shape", "[study]\nname = \"shape\"\n", runs_, fixed_now);
  }
  Claim claim(std::string_view owner = "worker-1") {
    auto claimed = store_.claim_next("shape", owner, seconds(60), fixed_now);
    EXPECT_TRUE(claimed);
    return claimed.value_or(Claim{});
  }

  TempDir dir_;
  std::vector<RunSpec> runs_ = testing::sample_runs(5);
  ResultStore store_;
};

TEST_F(ResultStoreTest, RegistrationIsIdempotentAndKeepsStatus) {
  const Claim first = claim();
  store_.finish_run({first.run_id, "worker-1", testing::sample_drops(3), {}, 1, "h", "v"});
  auto more = testing::sample_runs(7);
  more[0].params_json = R"({"changed":true})";  // same id: the stored run is kept as it was
  store_.register_study("shape", "[study]\nname = \"shape\"\n# edited\n", more, fixed_now);
  EXPECT_EQ(store_.count_by_status("shape"), (StatusCounts{6, 0, 1, 0}));
  EXPECT_EQ(store_.load_drops(first.run_id).size(), 3u);
  EXPECT_EQ(count(store_, "SELECT count(*) FROM runs WHERE params_json LIKE '%changed%'"), 0);
  EXPECT_EQ(count(store_, "SELECT count(*) FROM studies WHERE study_text LIKE '%edited%'"), 1);
}

TEST_F(ResultStoreTest, ARunCanBelongToSeveralStudies) {
  store_.register_study("other", "text", std::span(runs_).first(2), fixed_now);
  EXPECT_EQ(store_.count_by_status("other").total(), 2);
  EXPECT_EQ(store_.count_by_status().total(), 5);
  const Claim claimed = claim();
  store_.finish_run({claimed.run_id, "worker-1", {}, {}, 1, "h", "v"});
  EXPECT_EQ(store_.count_by_status("other").done, 1);  // the same run, done for both
  EXPECT_EQ(store_.claim_next("other", "w", seconds(60), fixed_now)->run_id, runs_[1].id);
}

TEST_F(ResultStoreTest, ClaimsFollowRegistrationOrderAndRunOut) {
  for (const RunSpec& run : runs_) {
    const Claim claimed = claim();
    EXPECT_EQ(claimed.run_id, run.id);
    EXPECT_EQ(claimed.params_json, run.params_json);
    EXPECT_EQ(claimed.seed, run.seed);
    EXPECT_EQ(claimed.attempt, 1);
  }
  EXPECT_FALSE(store_.claim_next("shape", "worker-1", seconds(60), fixed_now));
  EXPECT_EQ(store_.count_by_status("shape"), (StatusCounts{0, 5, 0, 0}));
}

// The claim walks the study in position order (through its index): a run released behind the
// last claim is the next one claimed.
TEST_F(ResultStoreTest, ARunReleasedBehindTheLastClaimIsClaimedNext) {
  claim();
  claim();
  claim();
  store_.release_run(runs_[0].id, "worker-1");
  std::vector<std::string> later;
  while (auto taken = store_.claim_next("shape", "worker-1", seconds(60), fixed_now)) {
    later.push_back(taken->run_id);
  }
  EXPECT_EQ(later, (std::vector<std::string>{runs_[0].id, runs_[3].id, runs_[4].id}));
  EXPECT_EQ(store_.count_by_status("shape"), (StatusCounts{0, 5, 0, 0}));
}

TEST_F(ResultStoreTest, ExpiredLeaseIsReclaimedAndTheOldOwnerLocksOut) {
  for (std::size_t i = 0; i < runs_.size(); ++i) claim("dead-process");
  EXPECT_FALSE(store_.claim_next("shape", "alive", seconds(60), fixed_now + seconds(59)));
  const auto taken = store_.claim_next("shape", "alive", seconds(60), fixed_now + seconds(60));
  ASSERT_TRUE(taken);
  EXPECT_EQ(taken->run_id, runs_[0].id);
  EXPECT_EQ(taken->attempt, 2);
  EXPECT_THROW(store_.finish_run({taken->run_id, "dead-process", {}, {}, 1, "h", "v"}), StoreError);
  EXPECT_FALSE(store_.renew_lease(taken->run_id, "dead-process", seconds(60), fixed_now));
  EXPECT_THROW(store_.save_checkpoint(taken->run_id, "dead-process", 5, {}, fixed_now), StoreError);
  EXPECT_NO_THROW(store_.finish_run({taken->run_id, "alive", {}, {}, 1, "h", "v"}));
}

TEST_F(ResultStoreTest, RenewedLeaseIsNotReclaimed) {
  for (std::size_t i = 0; i < runs_.size(); ++i) claim();
  ASSERT_TRUE(store_.renew_lease(runs_[2].id, "worker-1", seconds(600), fixed_now + seconds(30)));
  const auto later = fixed_now + seconds(120);
  std::vector<std::string> reclaimed;
  while (auto taken = store_.claim_next("shape", "other", seconds(60), later)) {
    reclaimed.push_back(taken->run_id);
  }
  EXPECT_EQ(reclaimed.size(), runs_.size() - 1);
  EXPECT_EQ(std::count(reclaimed.begin(), reclaimed.end(), runs_[2].id), 0);
}

TEST_F(ResultStoreTest, FinishedRunReadsBackExactly) {
  const Claim claimed = claim();
  const auto drops = testing::sample_drops(50, 3);
  std::vector<RunScalar> results = testing::sample_results(31.25);
  results.push_back({"undefined", std::numeric_limits<double>::quiet_NaN(), "1"});
  store_.finish_run({claimed.run_id, "worker-1", drops, results, 12.5, "node7", "v0.1"}, fixed_now);
  const auto back = store_.load_drops(claimed.run_id);
  ASSERT_EQ(back.size(), drops.size());
  for (std::size_t i = 0; i < drops.size(); ++i) {
    EXPECT_TRUE(testing::same_record(back[i], drops[i])) << "drop " << i + 1;
  }
  const auto scalars = store_.load_results(claimed.run_id);
  ASSERT_EQ(scalars.size(), 3u);
  EXPECT_EQ(scalars[0].name, "avalanches");
  EXPECT_EQ(scalars[1].name, "slope_mean_deg");
  EXPECT_EQ(scalars[1].value, 31.25);
  EXPECT_EQ(scalars[1].unit, "deg");
  EXPECT_TRUE(std::isnan(scalars[2].value));
  const auto listed = store_.list_runs("shape");
  EXPECT_EQ(listed[0].status, RunStatus::done);
  EXPECT_EQ(listed[0].wall_s, 12.5);
  EXPECT_FALSE(listed[0].lease_owner);
  EXPECT_EQ(count(store_,
                  "SELECT count(*) FROM runs WHERE host = 'node7' AND "
                  "finished = '2027-01-15T08:00:00.000Z'"),
            1);
}

// A row that fails half-way through the finish (a duplicate drop) must leave nothing behind:
// no drops, no results, status still running under its owner.
TEST_F(ResultStoreTest, FinishIsAtomicWhenARowFailsMidway) {
  const Claim claimed = claim();
  store_.save_checkpoint(claimed.run_id, "worker-1", 20, {}, fixed_now);
  auto drops = testing::sample_drops(40);
  drops[30].drop = drops[10].drop;
  const auto results = testing::sample_results(30);
  EXPECT_THROW(store_.finish_run({claimed.run_id, "worker-1", drops, results, 1, "h", "v"}),
               StoreError);
  EXPECT_EQ(count(store_, "SELECT count(*) FROM drops"), 0);
  EXPECT_EQ(count(store_, "SELECT count(*) FROM results"), 0);
  EXPECT_EQ(store_.list_runs("shape")[0].status, RunStatus::running);
  EXPECT_EQ(store_.load_checkpoint(claimed.run_id)->drop, 20);
  // The owner can still finish it properly.
  drops = testing::sample_drops(40);
  store_.finish_run({claimed.run_id, "worker-1", drops, results, 1, "h", "v"});
  EXPECT_EQ(count(store_, "SELECT count(*) FROM drops"), 40);
  EXPECT_FALSE(store_.load_checkpoint(claimed.run_id));  // a done run needs none
}

// The same from another connection, as a second process would see it while the finish is
// under way: the half-written transaction is never visible.
TEST_F(ResultStoreTest, OtherConnectionsNeverSeeAHalfFinishedRun) {
  const Claim claimed = claim();
  SqliteDb observer = open_store_read_only(dir_.file("results.sqlite"));
  {
    Transaction transaction(store_.db());
    store_.db()
        .prepare("INSERT INTO results VALUES (?1, 'slope_mean_deg', 30, 'deg')")
        .bind_all(claimed.run_id)
        .run();
    store_.db()
        .prepare("UPDATE runs SET status = 'done' WHERE id = ?1")
        .bind_all(claimed.run_id)
        .run();
    Statement seen = observer.prepare(
        "SELECT (SELECT count(*) FROM results), (SELECT count(*) FROM runs WHERE status='done')");
    ASSERT_TRUE(seen.step());
    EXPECT_EQ(seen.column_int(0), 0);
    EXPECT_EQ(seen.column_int(1), 0);
  }  // destroyed without commit: as if the process had been killed here
  Statement after = observer.prepare("SELECT count(*) FROM runs WHERE status = 'done'");
  ASSERT_TRUE(after.step());
  EXPECT_EQ(after.column_int(0), 0);
}

TEST_F(ResultStoreTest, FailedRunsAreRetriedFromScratch) {
  const Claim claimed = claim();
  store_.save_checkpoint(claimed.run_id, "worker-1", 7, {}, fixed_now);
  store_.fail_run(claimed.run_id, "worker-1", "unstable: overlap > 0.5 r at drop 8", fixed_now);
  auto listed = store_.list_runs("shape");
  EXPECT_EQ(listed[0].status, RunStatus::failed);
  EXPECT_THAT(listed[0].error.value_or(""), HasSubstr("unstable"));
  EXPECT_EQ(store_.count_by_status("shape").failed, 1);
  // The sweep goes on with the others; the failed run is not claimed again by itself.
  EXPECT_EQ(claim().run_id, runs_[1].id);
  EXPECT_EQ(store_.reset_failed("shape"), 1);
  EXPECT_FALSE(store_.load_checkpoint(claimed.run_id));
  const Claim retry = claim();
  EXPECT_EQ(retry.run_id, claimed.run_id);
  EXPECT_EQ(retry.attempt, 2);
  EXPECT_FALSE(store_.list_runs("shape")[0].error);
}

TEST_F(ResultStoreTest, ReleasedRunKeepsItsCheckpointForTheNextClaim) {
  const Claim claimed = claim();
  const std::vector<std::byte> state{std::byte{1}, std::byte{2}, std::byte{3}};
  store_.save_checkpoint(claimed.run_id, "worker-1", 10, state, fixed_now);
  const std::vector<std::byte> newer{std::byte{9}};
  store_.save_checkpoint(claimed.run_id, "worker-1", 20, newer, fixed_now);
  store_.release_run(claimed.run_id, "worker-1");
  EXPECT_EQ(store_.count_by_status("shape").pending, 5);
  EXPECT_EQ(claim("worker-2").run_id, claimed.run_id);
  const auto checkpoint = store_.load_checkpoint(claimed.run_id);
  ASSERT_TRUE(checkpoint);
  EXPECT_EQ(checkpoint->drop, 20);
  EXPECT_EQ(checkpoint->state, newer);
  EXPECT_EQ(count(store_, "SELECT count(*) FROM checkpoints"), 1);
}

TEST_F(ResultStoreTest, SnapshotsRoundTripThroughTheStore) {
  const PileSnapshot at_10 = testing::sample_snapshot(10, 25);
  const PileSnapshot at_20 = testing::sample_snapshot(20, 30);
  store_.save_snapshot(runs_[0].id, at_20, fixed_now);
  store_.save_snapshot(runs_[0].id, at_10, fixed_now);
  EXPECT_EQ(store_.snapshot_drops(runs_[0].id), (std::vector<std::int64_t>{10, 20}));
  const auto back = store_.load_snapshot(runs_[0].id, 20);
  ASSERT_TRUE(back);
  EXPECT_EQ(encode_snapshot(*back), encode_snapshot(at_20));
  EXPECT_FALSE(store_.load_snapshot(runs_[0].id, 15));
}

TEST_F(ResultStoreTest, CorruptSnapshotBlobIsReportedWithRunAndDrop) {
  store_.db()
      .prepare("INSERT INTO snapshots VALUES (?1, 5, x'00010203', 'now')")
      .bind_all(runs_[0].id)
      .run();
  try {
    store_.load_snapshot(runs_[0].id, 5);
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_THAT(error.what(), HasSubstr(runs_[0].id));
    EXPECT_THAT(error.what(), HasSubstr("drop 5"));
  }
}

TEST_F(ResultStoreTest, AnalysesAreStoredByKey) {
  const AnalysisRecord record{"shape-v1-abc", "shape_value", R"({"window":10})", R"(["run-000"])",
                              R"({"S":0.93})"};
  store_.save_analysis(record, fixed_now);
  const auto back = store_.load_analysis("shape-v1-abc");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->result_json, record.result_json);
  EXPECT_EQ(back->run_ids_json, record.run_ids_json);
  EXPECT_FALSE(store_.load_analysis("missing"));
}

TEST_F(ResultStoreTest, InvalidParameterJsonIsRefused) {
  auto bad = testing::sample_runs(1);
  bad[0].id = "bad";
  bad[0].params_json = "{not json";
  EXPECT_THROW(store_.register_study("broken", "text", bad, fixed_now), StoreError);
  EXPECT_EQ(store_.count_by_status().total(), 5);
}

}  // namespace
}  // namespace sandpile::store
