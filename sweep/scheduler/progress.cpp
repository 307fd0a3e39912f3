// Counters are plain atomics (bumped once per drop at most); drawing happens on its own thread
// so a slow terminal never holds up a worker.
#include "sweep/scheduler/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "sweep/scheduler/terminal.hpp"

namespace sandpile::scheduler {

Progress::Progress(const ProgressCounts& initial)
    : done_(initial.done),
      running_(initial.running),
      failed_(initial.failed),
      pending_(initial.pending),
      remaining_(initial.drops_remaining) {}

void Progress::run_started() {
  --pending_;
  ++running_;
}

void Progress::run_finished() {
  --running_;
  ++done_;
}

void Progress::run_failed(std::int64_t drops_not_done) {
  --running_;
  ++failed_;
  remaining_ -= drops_not_done;
}

void Progress::run_released() {
  --running_;
  ++pending_;
}

void Progress::drops_done(std::int64_t new_drops, std::int64_t resumed) {
  session_drops_ += new_drops;
  remaining_ -= new_drops + resumed;
}

ProgressCounts Progress::counts() const {
  return {done_.load(), running_.load(), failed_.load(), pending_.load(), remaining_.load()};
}

namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const auto s = static_cast<std::int64_t>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, s % 3600 / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

}  // namespace

std::string progress_line(const ProgressCounts& c, double drops_per_s) {
  const std::int64_t total = c.done + c.running + c.failed + c.pending;
  const double eta =
      drops_per_s > 0 ? static_cast<double>(c.drops_remaining) / drops_per_s : std::nan("");
  return fmt::format("{}/{} done, {} running, {} failed, {} pending | {:.1f} drops/s | ETA {}",
                     c.done, total, c.running, c.failed, c.pending, drops_per_s,
                     c.drops_remaining <= 0 ? std::string("0s") : duration_text(eta));
}

ProgressDisplay::ProgressDisplay(const Progress& progress, bool quiet,
                                 std::chrono::seconds plain_interval)
    : progress_(progress),
      quiet_(quiet),
      terminal_(stderr_takes_escape_codes()),
      interval_(terminal_ ? std::chrono::milliseconds(250)
                          : std::chrono::duration_cast<std::chrono::milliseconds>(plain_interval)),
      started_(std::chrono::steady_clock::now()) {
  if (!quiet_) thread_ = std::thread([this] { loop(); });
}

ProgressDisplay::~ProgressDisplay() {
  if (quiet_) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  draw(true);
}

void ProgressDisplay::loop() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, interval_, [this] { return stopping_; })) draw(false);
}

void ProgressDisplay::draw(bool last) {
  const ProgressCounts c = progress_.counts();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double rate = elapsed > 0 ? static_cast<double>(progress_.session_drops()) / elapsed : 0;
  const std::string line = progress_line(c, rate);
  if (!terminal_) {
    fmt::print(stderr, "sandpile run: {}\n", line);
    return;
  }
  const std::int64_t total = c.done + c.running + c.failed + c.pending;
  constexpr int width = 24;
  const auto filled = total > 0 ? static_cast<int>(width * (c.done + c.failed) / total) : width;
  fmt::print(stderr, "\r\033[K[{:#<{}}{:.<{}}] {}{}", "", filled, "", width - filled, line,
             last ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace sandpile::scheduler
