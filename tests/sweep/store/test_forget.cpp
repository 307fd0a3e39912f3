// forget: a study takes its own runs and every row of theirs with it, and leaves the runs another
// study lists; a run leaves every study; the plan counts exactly what the removal removes.
#include <gtest/gtest.h>

#include "store_test_support.hpp"
#include "sweep/store/forget.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::store::testing {
namespace {

std::int64_t count(SqliteDb& db, std::string_view sql) {
  Statement s = db.prepare(sql);
  s.step();
  return s.column_int(0);
}

std::string text(SqliteDb& db, std::string_view sql) {
  Statement s = db.prepare(sql);
  s.step();
  return s.column_text(0);
}

// Study "a" holds runs 0-2, study "b" runs 2-3; run 2 is done with drops, results, a snapshot.
void fill(ResultStore& store) {
  const std::vector<RunSpec> runs = sample_runs(4);
  store.register_study("a", "text a", std::span(runs).subspan(0, 3), fixed_now);
  store.register_study("b", "text b", std::span(runs).subspan(2, 2), fixed_now);
  for (int k = 0; k < 3; ++k) {
    const auto claim = store.claim_next("a", "owner", std::chrono::seconds(60), fixed_now);
    ASSERT_TRUE(claim);
    const auto drops = sample_drops(5, k);
    const auto results = sample_results(20 + k);
    store.save_snapshot(claim->run_id, sample_snapshot(5, 3), fixed_now);
    store.finish_run({claim->run_id, "owner", drops, results, 1.0, "host", "v"}, fixed_now);
  }
}

TEST(Forget, AStudyTakesItsOwnRunsWithTheirRowsAndKeepsSharedOnes) {
  TempDir dir;
  ResultStore store(dir.file("r.sqlite"));
  fill(store);
  SqliteDb& db = store.db();
  const ForgetTarget target{ForgetTarget::Kind::study, "a"};
  const ForgetPlan planned = plan_forget(db, target, fixed_now);
  EXPECT_EQ(planned.runs, (std::vector<std::string>{"run-000", "run-001"}));
  EXPECT_EQ(planned.shared, (std::vector<std::string>{"run-002"}));
  EXPECT_EQ(planned.drops, 10);
  EXPECT_EQ(planned.snapshots, 2);
  const ForgetPlan removed = forget(db, target, fixed_now);
  EXPECT_EQ(removed.runs, planned.runs);
  EXPECT_EQ(count(db, "SELECT count(*) FROM studies"), 1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs"), 2);
  EXPECT_EQ(count(db, "SELECT count(*) FROM drops"), 5);
  EXPECT_EQ(count(db, "SELECT count(*) FROM snapshots"), 1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE study = 'a'"), 0);
  // The kept run was registered by "a" first; it now names the study that still lists it.
  EXPECT_EQ(text(db, "SELECT study FROM runs WHERE id = 'run-002'"), "b");
  EXPECT_EQ(count(db, "SELECT count(*) FROM pragma_foreign_key_check"), 0);
}

TEST(Forget, ARunLeavesEveryStudyAndTheRestStays) {
  TempDir dir;
  ResultStore store(dir.file("r.sqlite"));
  fill(store);
  SqliteDb& db = store.db();
  forget(db, {ForgetTarget::Kind::run, "run-002"}, fixed_now);
  EXPECT_EQ(count(db, "SELECT count(*) FROM study_runs WHERE run_id = 'run-002'"), 0);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs"), 3);
  EXPECT_EQ(count(db, "SELECT count(*) FROM drops"), 10);
  EXPECT_EQ(count(db, "SELECT count(*) FROM studies"), 2);
}

TEST(Forget, ARunHeldByALiveLeaseIsRefusedAndNothingIsRemoved) {
  TempDir dir;
  ResultStore store(dir.file("r.sqlite"));
  fill(store);
  ASSERT_TRUE(store.claim_next("b", "other", std::chrono::seconds(600), fixed_now));
  SqliteDb& db = store.db();
  EXPECT_THROW(forget(db, {ForgetTarget::Kind::study, "b"}, fixed_now), StoreError);
  EXPECT_EQ(count(db, "SELECT count(*) FROM runs"), 4);
  EXPECT_THROW(forget(db, {ForgetTarget::Kind::study, "nope"}, fixed_now), StoreError);
}

}  // namespace
}  // namespace sandpile::store::testing
