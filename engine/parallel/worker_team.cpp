#include "engine/parallel/worker_team.hpp"

#include <stdexcept>
#include <string>

namespace sandpile {

namespace {
// A step's loops last microseconds to milliseconds: a worker spins this many rounds before it
// sleeps on the generation counter, so that back-to-back loops do not pay a futex wake each.
constexpr int spin_rounds = 4000;
}  // namespace

WorkerTeam::WorkerTeam(int threads, std::size_t min_share) : size_(threads), min_share_(min_share) {
  if (threads < 1)
    throw std::invalid_argument("threads must be at least 1, got " + std::to_string(threads));
  errors_.resize(static_cast<std::size_t>(threads));
  threads_.reserve(static_cast<std::size_t>(threads - 1));
  for (int s = 1; s < threads; ++s) threads_.emplace_back([this, s] { work(s); });
}

WorkerTeam::~WorkerTeam() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerTeam::run_slice(int s) {
  try {
    fn_(body_, slice_begin(n_, s), slice_begin(n_, s + 1), s);
  } catch (...) {
    errors_[static_cast<std::size_t>(s)] = std::current_exception();
  }
}

void WorkerTeam::dispatch(std::size_t n, SliceFn fn, void* body) {
  fn_ = fn;
  body_ = body;
  n_ = n;
  pending_.store(size_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  run_slice(0);
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin)
    if (spin > spin_rounds) {
      int left = pending_.load(std::memory_order_acquire);
      if (left != 0) pending_.wait(left, std::memory_order_acquire);
    }
  for (auto& e : errors_)
    if (e) {
      auto first = e;
      for (auto& f : errors_) f = nullptr;
      std::rethrow_exception(first);
    }
}

void WorkerTeam::work(int s) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t g = generation_.load(std::memory_order_acquire);
    for (int spin = 0; g == seen; ++spin) {
      if (spin > spin_rounds) generation_.wait(seen, std::memory_order_acquire);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_relaxed)) return;
    run_slice(s);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace sandpile
