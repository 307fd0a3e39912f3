// Progress of a sweep on stderr: counters the workers bump, and a thread that redraws a bar
// (done/running/failed/pending, drops per second, share of the work, ETA) on a terminal, or
// prints a plain line every interval when stderr is a file or a pipe (cluster logs). The bar
// and the ETA count work, not runs: drop k of a heap integrates about k grains, so the last
// drops of a run cost far more than the first, and a sweep's first minutes say little.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace sandpile::scheduler {

// The relative cost of one run's drops (the disk-steps model of sweep/study/study_check.hpp
// without its time step, which only a built scene knows): drop k costs disks_per_grain · k.
// A run of explicit bodies costs `whole` (disks · simulated seconds), counted when it ends.
struct RunWeight {
  std::int64_t grains = 0;
  double disks_per_grain = 1;
  double whole = 0;
  double total() const;
  double drops(std::int64_t from, std::int64_t to) const;  // drops from+1 … to
};

struct ProgressCounts {
  std::int64_t done = 0, running = 0, failed = 0, pending = 0;
  std::int64_t drops_remaining = 0;  // drops of the runs not yet done or failed
  double work_remaining = 0;         // RunWeight units of those runs
};

class Progress {
 public:
  // `open` holds the weights of the runs in scope that are not done or failed.
  Progress(const ProgressCounts& initial, std::map<std::string, RunWeight, std::less<>> open);

  void run_started();
  void run_finished(std::string_view run_id);
  void run_failed(std::string_view run_id, std::int64_t drops_not_done);
  void run_released(std::string_view run_id);  // interrupted: back to pending
  // Once per drop; `resumed` drops come from a checkpoint and do not count as this session's.
  void drops_done(std::string_view run_id, std::int64_t new_drops, std::int64_t resumed);

  ProgressCounts counts() const;
  std::int64_t session_drops() const { return session_drops_.load(); }
  double session_work() const;
  double initial_work() const { return initial_work_; }

 private:
  struct Open {
    RunWeight weight;
    std::int64_t drops = 0;  // counted so far in this process
    double counted = 0;      // work taken off work_remaining for it so far
  };
  void settle(Open& run);  // takes the rest of its work off the remaining

  std::atomic<std::int64_t> done_, running_, failed_, pending_, remaining_;
  std::atomic<std::int64_t> session_drops_{0};
  mutable std::mutex work_mutex_;
  std::map<std::string, Open, std::less<>> open_;
  double work_remaining_ = 0, session_work_ = 0, initial_work_ = 0;
};

// "42s", "3m05s", "2h10m", "4d03h".
std::string duration_text(double seconds);

// One line: "12/40 done, 2 running, 1 failed, 25 pending | 350 drops/s | 37 % of the work |
// ETA 1m20s"; `work_per_s` is this session's rate in RunWeight units.
std::string progress_line(const ProgressCounts& counts, double drops_per_s, double work_per_s,
                          double work_fraction);

class ProgressDisplay {
 public:
  // Draws every 0.25 s on a terminal, every `plain_interval` otherwise; silent when quiet.
  ProgressDisplay(const Progress& progress, bool quiet, std::chrono::seconds plain_interval);
  ~ProgressDisplay();  // stops the thread and draws the last state
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

 private:
  void loop();
  void draw(bool last);

  const Progress& progress_;
  bool quiet_, terminal_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace sandpile::scheduler
