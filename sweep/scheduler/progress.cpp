// Run counters are plain atomics; the work ledger takes a mutex once per drop, which is
// nothing beside a drop. Drawing happens on its own thread so a slow terminal never holds up
// a worker.
#include "sweep/scheduler/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/scheduler/terminal.hpp"

namespace sandpile::scheduler {

double RunWeight::total() const {
  return grains > 0 ? drops(0, grains) : whole;
}

double RunWeight::drops(std::int64_t from, std::int64_t to) const {
  const auto sum_to = [](std::int64_t n) {
    return static_cast<double>(n) * static_cast<double>(n + 1) / 2;
  };
  return disks_per_grain * (sum_to(to) - sum_to(from));
}

Progress::Progress(const ProgressCounts& initial,
                   std::map<std::string, RunWeight, std::less<>> open)
    : done_(initial.done),
      running_(initial.running),
      failed_(initial.failed),
      pending_(initial.pending),
      remaining_(initial.drops_remaining) {
  for (auto& [id, weight] : open) {
    work_remaining_ += weight.total();
    open_.emplace(id, Open{weight, 0, 0});
  }
  initial_work_ = work_remaining_;
}

void Progress::settle(Open& run) {
  work_remaining_ -= run.weight.total() - run.counted;
  run.counted = run.weight.total();
}

void Progress::run_started() {
  --pending_;
  ++running_;
}

void Progress::run_finished(std::string_view run_id) {
  --running_;
  ++done_;
  std::lock_guard lock(work_mutex_);
  if (const auto it = open_.find(run_id); it != open_.end()) {
    // Explicit bodies report no drops: their whole cost is this session's work now.
    if (it->second.weight.grains == 0)
      session_work_ += it->second.weight.whole - it->second.counted;
    settle(it->second);
  }
}

void Progress::run_failed(std::string_view run_id, std::int64_t drops_not_done) {
  --running_;
  ++failed_;
  remaining_ -= drops_not_done;
  std::lock_guard lock(work_mutex_);
  if (const auto it = open_.find(run_id); it != open_.end()) settle(it->second);
}

void Progress::run_released(std::string_view run_id) {
  --running_;
  ++pending_;
  // Its next claim resumes from a checkpoint and reports those drops again.
  std::lock_guard lock(work_mutex_);
  if (const auto it = open_.find(run_id); it != open_.end()) {
    work_remaining_ += it->second.counted;
    it->second.counted = 0;
    it->second.drops = 0;
  }
}

void Progress::drops_done(std::string_view run_id, std::int64_t new_drops, std::int64_t resumed) {
  session_drops_ += new_drops;
  remaining_ -= new_drops + resumed;
  std::lock_guard lock(work_mutex_);
  const auto it = open_.find(run_id);
  if (it == open_.end()) return;
  Open& run = it->second;
  const double resumed_work = run.weight.drops(run.drops, run.drops + resumed);
  run.drops += resumed;
  const double new_work = run.weight.drops(run.drops, run.drops + new_drops);
  run.drops += new_drops;
  run.counted += resumed_work + new_work;
  work_remaining_ -= resumed_work + new_work;
  session_work_ += new_work;
}

ProgressCounts Progress::counts() const {
  std::lock_guard lock(work_mutex_);
  return {done_.load(),    running_.load(),   failed_.load(),
          pending_.load(), remaining_.load(), work_remaining_};
}

double Progress::session_work() const {
  std::lock_guard lock(work_mutex_);
  return session_work_;
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds >= 1e9) return fmt::format("{:.2g} years", seconds / (365.25 * 86400));
  const auto s = static_cast<std::int64_t>(std::llround(seconds));
  if (s >= 86400) return fmt::format("{}d{:02}h", s / 86400, s % 86400 / 3600);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, s % 3600 / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

std::string progress_line(const ProgressCounts& c, double drops_per_s, double work_per_s,
                          double work_fraction) {
  const std::int64_t total = c.done + c.running + c.failed + c.pending;
  // Nothing measured yet is "?", not 0: only an empty remainder is done.
  const double eta = work_per_s > 0 ? c.work_remaining / work_per_s : std::nan("");
  return fmt::format(
      "{}/{} done, {} running, {} failed, {} pending | {:.1f} drops/s | {:.0f} % of the work | "
      "ETA {}",
      c.done, total, c.running, c.failed, c.pending, drops_per_s, 100 * work_fraction,
      c.work_remaining <= 0 ? std::string("0s") : duration_text(eta));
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
  const double drops_rate =
      elapsed > 0 ? static_cast<double>(progress_.session_drops()) / elapsed : 0;
  const double work_rate = elapsed > 0 ? progress_.session_work() / elapsed : 0;
  const double initial = progress_.initial_work();
  const double fraction = initial > 0 ? std::clamp(1 - c.work_remaining / initial, 0.0, 1.0) : 1.0;
  const std::string line = progress_line(c, drops_rate, work_rate, fraction);
  if (!terminal_) {
    fmt::print(stderr, "sandpile run: {}\n", line);
    return;
  }
  constexpr int width = 24;
  const auto filled = static_cast<int>(width * fraction);
  fmt::print(stderr, "\r\033[K[{:#<{}}{:.<{}}] {}{}", "", filled, "", width - filled, line,
             last ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace sandpile::scheduler
