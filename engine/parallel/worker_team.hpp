// Threads inside one pile: a fixed team of K threads that runs one loop at a time, cut into K
// contiguous slices of its index range, slice s being [n·s/K, n·(s+1)/K). The cut depends on
// n and K only, never on timing, and each loop the engine hands the team writes disjoint data
// per slice; so a step gives the same bits whatever K, and K = 1 runs the plain loop on the
// caller with no thread and no synchronisation at all. A loop too short to pay for the
// hand-over (a few microseconds) runs whole on the caller too: with the same bits, since
// nothing depends on the cut.
//
// Which thread runs a slice is not fixed: each slice is claimed by whichever thread of the
// team comes first, the caller included. With more threads than free cores a worker is often
// not scheduled when a loop starts; had it owned a slice, every loop (several per step) would
// wait for the kernel to run it, and a pile ran 18 times slower at K = 2 beside one other job.
// Claimed, its slice is run by the caller and the pile runs at about the speed of one thread.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#include "engine/state/disk_range.hpp"

namespace sandpile {

class WorkerTeam {
 public:
  // 1 ≤ threads ≤ max_threads (the caller is one of them); throws std::invalid_argument
  // otherwise. Loops of fewer than min_share items are not shared.
  static constexpr int max_threads = 255;
  explicit WorkerTeam(int threads = 1, std::size_t min_share = 4096);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int size() const { return size_; }
  // Whether run() shares a loop of n items out among the threads.
  bool shares(std::size_t n) const { return size_ > 1 && n >= min_share_; }

  // The bounds of slice s of n items.
  std::size_t slice_begin(std::size_t n, int s) const {
    return n * static_cast<std::size_t>(s) / static_cast<std::size_t>(size_);
  }

  // Calls body(begin, end, s) for every slice s of [0, n) (empty slices included, so that
  // per-slice results can be merged in slice order) and returns when all are done; or, when
  // the loop is not shared, body(0, n, 0) alone. An exception thrown in a slice is rethrown
  // here, the one of the lowest slice first.
  template <class Body>
  void run(std::size_t n, Body&& body) {
    if (!shares(n)) {
      body(std::size_t{0}, n, 0);
      return;
    }
    auto call = [](void* b, std::size_t first, std::size_t last, int s) {
      (*static_cast<std::remove_reference_t<Body>*>(b))(first, last, s);
    };
    dispatch(n, call, &body);
  }

 private:
  using SliceFn = void (*)(void*, std::size_t, std::size_t, int);
  void dispatch(std::size_t n, SliceFn fn, void* body);
  void work();
  // Runs the slices of loop `generation` that no thread has claimed yet, until none is left
  // (or that loop is over).
  void claim_slices(std::uint64_t generation);
  void run_slice(int s);

  int size_;
  std::size_t min_share_;
  std::vector<std::thread> threads_;
  std::vector<std::exception_ptr> errors_;
  // The loop being run, published by a new generation number.
  SliceFn fn_ = nullptr;
  void* body_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::uint64_t> generation_{0};
  // The next slice to claim in its high bits' loop: generation << 8 | slice. A thread that
  // woke for a loop already over cannot claim a slice of the next one by mistake.
  std::atomic<std::uint64_t> claim_{0};
  std::atomic<int> pending_{0};  // slices not yet finished
  std::atomic<bool> stop_{false};
};

// Calls f with the range, or with each thread's slice of it (a DiskInterval or ListedSlice).
template <class Range, class F>
void for_slices(WorkerTeam& team, const Range& range, F&& f) {
  if (!team.shares(range.size())) {
    f(range);
    return;
  }
  team.run(range.size(), [&](std::size_t b, std::size_t e, int) { f(slice_of(range, b, e)); });
}

}  // namespace sandpile
