// How a drop asks whether to stop: the request (an atomic load, or an MPI probe) costs little
// but not nothing, and a step costs from a fraction of a microsecond to tens of milliseconds,
// so the clock is read every few steps and the request asked about every 10 ms of wall time.
// A stop is then seen within about 10 ms plus a few steps, whatever the step.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

namespace sandpile {

class StopPoll {
 public:
  // `asked` must outlive the poll; an empty function never stops.
  explicit StopPoll(const std::function<bool()>& asked)
      : asked_(asked ? &asked : nullptr), last_(Clock::now() - period) {}

  // Called before each step; true once the request holds.
  bool stop() {
    if (asked_ == nullptr || ++calls_ % clock_every != 0) return false;
    const auto now = Clock::now();
    if (now - last_ < period) return false;
    last_ = now;
    return (*asked_)();
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::int64_t clock_every = 8;  // steps
  static constexpr std::chrono::milliseconds period{10};
  const std::function<bool()>* asked_;
  Clock::time_point last_;
  std::int64_t calls_ = 0;
};

}  // namespace sandpile
