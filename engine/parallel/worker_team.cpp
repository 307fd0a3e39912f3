#include "engine/parallel/worker_team.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace sandpile {

namespace {
// A step's loops last tens of microseconds to milliseconds, and its slices finish some
// microseconds apart. A thread that waits spins this long before it sleeps: a sleep costs a
// futex wake of tens of microseconds (more on a virtual machine), several times per step.
constexpr auto spin_budget = std::chrono::microseconds(200);

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Spins until done() holds or the budget is spent; returns done().
template <class Done>
bool spin_until(Done&& done) {
  const auto until = std::chrono::steady_clock::now() + spin_budget;
  for (unsigned k = 1;; ++k) {
    if (done()) return true;
    cpu_relax();
    if (k % 64 == 0 && std::chrono::steady_clock::now() > until) return done();
  }
}
}  // namespace

WorkerTeam::WorkerTeam(int threads, std::size_t min_share) : size_(threads), min_share_(min_share) {
  if (threads < 1 || threads > max_threads)
    throw std::invalid_argument("threads must be between 1 and " + std::to_string(max_threads) +
                                ", got " + std::to_string(threads));
  errors_.resize(static_cast<std::size_t>(threads));
  threads_.reserve(static_cast<std::size_t>(threads - 1));
  for (int s = 1; s < threads; ++s) threads_.emplace_back([this] { work(); });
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

void WorkerTeam::claim_slices(std::uint64_t generation) {
  std::uint64_t c = claim_.load(std::memory_order_acquire);
  for (;;) {
    const auto slice = static_cast<int>(c & 0xff);
    if ((c >> 8) != generation || slice >= size_) return;
    // The acquire of a won claim makes the loop's fn_, body_ and n_ visible; the caller does
    // not change them before every claimed slice has finished.
    if (!claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire))
      continue;
    run_slice(slice);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
    c = claim_.load(std::memory_order_acquire);
  }
}

void WorkerTeam::dispatch(std::size_t n, SliceFn fn, void* body) {
  fn_ = fn;
  body_ = body;
  n_ = n;
  const std::uint64_t generation = generation_.load(std::memory_order_relaxed) + 1;
  pending_.store(size_, std::memory_order_relaxed);
  claim_.store(generation << 8, std::memory_order_release);
  generation_.store(generation, std::memory_order_release);
  generation_.notify_all();
  claim_slices(generation);
  if (!spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; }))
    for (int left; (left = pending_.load(std::memory_order_acquire)) != 0;)
      pending_.wait(left, std::memory_order_acquire);
  for (auto& e : errors_)
    if (e) {
      auto first = e;
      for (auto& f : errors_) f = nullptr;
      std::rethrow_exception(first);
    }
}

void WorkerTeam::work() {
  std::uint64_t seen = 0;
  for (;;) {
    if (!spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; }))
      while (generation_.load(std::memory_order_acquire) == seen)
        generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    claim_slices(seen);
  }
}

}  // namespace sandpile
