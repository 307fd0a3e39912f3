#include "sweep/store/read_interrupt.hpp"

#include <signal.h>
#include <sqlite3.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace sandpile::store {

namespace {

// A signal handler may neither lock nor allocate: fixed tables of atomics.
constexpr std::size_t max_connections = 16;
std::array<std::atomic<sqlite3*>, max_connections> connections{};
std::atomic<int> reads_in_progress{0};
std::atomic<int> interrupting_signal{0};

constexpr std::array<int, 2> handled_signals{SIGINT, SIGTERM};
std::array<struct sigaction, handled_signals.size()> previous{};

void pass_on(int signal) {
  for (std::size_t k = 0; k < handled_signals.size(); ++k) {
    if (handled_signals[k] != signal) continue;
    const struct sigaction& before = previous[k];
    if (!(before.sa_flags & SA_SIGINFO) && before.sa_handler != SIG_DFL &&
        before.sa_handler != SIG_IGN && before.sa_handler != nullptr) {
      before.sa_handler(signal);
      return;
    }
    if (before.sa_handler == SIG_IGN) return;
  }
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

extern "C" void interrupt_reads(int signal) {
  if (reads_in_progress.load() == 0) {
    pass_on(signal);
    return;
  }
  interrupting_signal.store(signal);
  for (auto& slot : connections) {
    if (sqlite3* db = slot.load()) sqlite3_interrupt(db);
  }
}

void install_handlers() {
  static const bool installed = [] {
    for (std::size_t k = 0; k < handled_signals.size(); ++k) {
      struct sigaction action {};
      action.sa_handler = interrupt_reads;
      sigemptyset(&action.sa_mask);
      ::sigaction(handled_signals[k], &action, &previous[k]);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

void make_interruptible(sqlite3* db) {
  install_handlers();
  for (auto& slot : connections) {
    sqlite3* empty = nullptr;
    if (slot.compare_exchange_strong(empty, db)) return;
  }
}

void forget_interruptible(sqlite3* db) {
  for (auto& slot : connections) {
    sqlite3* mine = db;
    slot.compare_exchange_strong(mine, nullptr);
  }
}

ReadInProgress::ReadInProgress(sqlite3* db) {
  for (const auto& slot : connections) {
    if (slot.load() == db) {
      counted_ = true;
      reads_in_progress.fetch_add(1);
      return;
    }
  }
}

ReadInProgress::~ReadInProgress() {
  if (counted_) reads_in_progress.fetch_sub(1);
}

int read_interrupted_by() {
  return interrupting_signal.load();
}

struct ReadDeadline::Watch {
  std::mutex mutex;
  std::condition_variable wake;
  bool done = false;
  std::atomic<bool> fired{false};
  std::thread thread;
};

ReadDeadline::ReadDeadline(sqlite3* db, std::chrono::milliseconds timeout) : watch_(new Watch) {
  watch_->thread = std::thread([db, timeout, w = watch_] {
    std::unique_lock lock(w->mutex);
    if (!w->wake.wait_for(lock, timeout, [w] { return w->done; })) {
      w->fired.store(true);
      sqlite3_interrupt(db);  // safe from another thread while the connection is open
    }
  });
}

ReadDeadline::~ReadDeadline() {
  {
    std::lock_guard lock(watch_->mutex);
    watch_->done = true;
  }
  watch_->wake.notify_all();
  watch_->thread.join();
  delete watch_;
}

bool ReadDeadline::timed_out() const {
  return watch_->fired.load();
}

}  // namespace sandpile::store
