// Concurrent claims from separate connections, as two `sandpile run` processes would make
// them: every run is claimed exactly once.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <thread>

#include "store_test_support.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::store {
namespace {

using std::chrono::seconds;

TEST(Claims, TwoConnectionsNeverClaimTheSameRun) {
  testing::TempDir dir;
  const auto path = dir.file("shared.sqlite");
  const int run_count = 300;
  {
    ResultStore store(path);
    store.register_study("shape", "text", testing::sample_runs(run_count));
  }
  const int workers = 2;
  std::vector<std::vector<std::string>> claimed(workers);
  {
    // Each worker opens its own connection, as a separate process would.
    std::vector<std::unique_ptr<ResultStore>> stores;
    for (int w = 0; w < workers; ++w) stores.push_back(std::make_unique<ResultStore>(path));
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
      threads.emplace_back([&, w] {
        const std::string owner = fmt::format("worker-{}", w);
        while (auto claim = stores[w]->claim_next("shape", owner, seconds(600))) {
          claimed[w].push_back(claim->run_id);
          // The simulation happens outside any transaction; without it one worker could keep
          // the write lock to itself (SQLite's busy wait is not fair). 2 ms, not less: a claim
          // under the sanitizer takes milliseconds, and with 0.2 ms, in one run, the other
          // worker, backing off in its busy handler, never found the lock free in 300 claims.
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          // Finish every other run, so claims interleave with writes of the other worker.
          if (claimed[w].size() % 2 == 0) {
            const auto drops = testing::sample_drops(2);
            stores[w]->finish_run({claim->run_id, owner, drops, {}, 0.0, "h", "v"});
          }
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  std::multiset<std::string> all;
  for (const auto& ids : claimed) all.insert(ids.begin(), ids.end());
  EXPECT_EQ(all.size(), static_cast<std::size_t>(run_count));
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size())
      << "a run was claimed twice";
  // Both workers got work, so the test did exercise contention.
  for (const auto& ids : claimed) EXPECT_GT(ids.size(), 0u);
  ResultStore store(path);
  const StatusCounts counts = store.count_by_status("shape");
  EXPECT_EQ(counts.total(), run_count);
  EXPECT_EQ(counts.pending, 0);
  EXPECT_EQ(counts.done + counts.running, run_count);
}

// Threads sharing one ResultStore (the scheduler's single writer) are serialised by its mutex.
TEST(Claims, ThreadsSharingOneStoreNeverClaimTheSameRun) {
  testing::TempDir dir;
  ResultStore store(dir.file("one.sqlite"));
  store.register_study("shape", "text", testing::sample_runs(200));
  std::vector<std::vector<std::string>> claimed(4);
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < claimed.size(); ++w) {
    threads.emplace_back([&, w] {
      while (auto claim = store.claim_next("shape", fmt::format("t{}", w), seconds(600))) {
        claimed[w].push_back(claim->run_id);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::set<std::string> unique;
  std::size_t total = 0;
  for (const auto& ids : claimed) {
    unique.insert(ids.begin(), ids.end());
    total += ids.size();
  }
  EXPECT_EQ(total, 200u);
  EXPECT_EQ(unique.size(), 200u);
}

}  // namespace
}  // namespace sandpile::store
