// The team's cut of a loop: every index once, in contiguous slices fixed by n and K alone, and
// an exception in a slice reaches the caller.
#include <gtest/gtest.h>

#include <sched.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/parallel/worker_team.hpp"

namespace sandpile {
namespace {

TEST(WorkerTeam, SlicesCoverEveryIndexOnceInContiguousBlocks) {
  for (int k : {1, 2, 3, 5}) {
    WorkerTeam team(k, 0);
    for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
      std::vector<int> owner(n, -1);
      std::vector<std::size_t> first(static_cast<std::size_t>(k)), last(first);
      std::atomic<int> calls{0};
      team.run(n, [&](std::size_t b, std::size_t e, int s) {
        ++calls;
        first[static_cast<std::size_t>(s)] = b;
        last[static_cast<std::size_t>(s)] = e;
        for (std::size_t i = b; i < e; ++i) owner[i] = s;
      });
      EXPECT_EQ(calls.load(), k) << "every slice is called, empty ones too";
      for (int s = 0; s < k; ++s) {
        EXPECT_EQ(first[static_cast<std::size_t>(s)], team.slice_begin(n, s));
        EXPECT_EQ(last[static_cast<std::size_t>(s)], team.slice_begin(n, s + 1));
      }
      for (std::size_t i = 1; i < n; ++i) EXPECT_LE(owner[i - 1], owner[i]);
      for (std::size_t i = 0; i < n; ++i) EXPECT_GE(owner[i], 0) << "index " << i;
    }
  }
}

TEST(WorkerTeam, ShortLoopsRunWholeOnTheCaller) {
  WorkerTeam team(2, 100);
  EXPECT_FALSE(team.shares(99));
  EXPECT_TRUE(team.shares(100));
  int calls = 0;
  team.run(99, [&](std::size_t b, std::size_t e, int s) {
    ++calls;
    EXPECT_EQ(b, 0u);
    EXPECT_EQ(e, 99u);
    EXPECT_EQ(s, 0);
  });
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(WorkerTeam(1, 0).shares(1000000));
}

TEST(WorkerTeam, EachLoopSeesWhatEverySliceWroteInTheLoopBefore) {
  WorkerTeam team(3, 0);
  std::vector<double> a(999, 0.0), b(a.size());
  const int rounds = 300;
  for (int round = 0; round < rounds; ++round) {
    // Every value comes from another slice's part of the other buffer, written one loop ago.
    team.run(a.size(), [&](std::size_t first, std::size_t last, int) {
      for (std::size_t i = first; i < last; ++i) b[i] = a[(i + 500) % a.size()] + 1;
    });
    std::swap(a, b);
  }
  for (double v : a) ASSERT_EQ(v, rounds);
}

TEST(WorkerTeam, AnExceptionInASliceIsRethrownByRunTheLowestSliceFirst) {
  WorkerTeam team(3, 0);
  try {
    team.run(30, [](std::size_t, std::size_t, int s) {
      if (s >= 1) throw std::runtime_error("slice " + std::to_string(s));
    });
    FAIL() << "nothing thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "slice 1");
  }
  std::atomic<int> done{0};
  team.run(3, [&](std::size_t b, std::size_t e, int) {
    if (b < e) ++done;  // the team still works after the throw
  });
  EXPECT_EQ(done.load(), 3);
}

TEST(WorkerTeam, FewerThanOneThreadOrMoreThanTheMaximumIsRefused) {
  EXPECT_THROW(WorkerTeam(0), std::invalid_argument);
  EXPECT_THROW(WorkerTeam(WorkerTeam::max_threads + 1), std::invalid_argument);
}

// With all its threads on one core, a worker is rarely running when a loop starts: the caller
// then runs the worker's slices itself instead of waiting for the kernel to schedule it.
TEST(WorkerTeam, SlicesOfAWorkerThatIsNotRunningAreRunByTheCaller) {
  cpu_set_t before;
  ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(sched_getcpu(), &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);  // the team's threads inherit it
  std::vector<int> by_caller(3, 0);
  {
    WorkerTeam team(3, 0);
    const auto caller = std::this_thread::get_id();
    std::vector<std::thread::id> ran_on(3);
    for (int round = 0; round < 200; ++round) {
      team.run(3, [&](std::size_t, std::size_t, int s) {
        ran_on[static_cast<std::size_t>(s)] = std::this_thread::get_id();
      });
      for (std::size_t s = 0; s < 3; ++s) by_caller[s] += ran_on[s] == caller;
    }
  }
  ASSERT_EQ(sched_setaffinity(0, sizeof before, &before), 0);
  EXPECT_GT(by_caller[1] + by_caller[2], 0) << "the caller never ran a worker's slice";
}

}  // namespace
}  // namespace sandpile
