#include "engine/measure/grow_pile.hpp"

#include <chrono>

namespace sandpile {

std::int64_t grow_pile(Runner& runner, DropMeasurement& measure, const GrowLimits& limits,
                       const std::function<void(const GrownDrop&)>& after_drop) {
  using Clock = std::chrono::steady_clock;
  // The runner asks the request only within this call.
  struct CutWithin {
    Runner& runner;
    bool on;
    ~CutWithin() {
      if (on) runner.cut_drops_on({});
    }
  } cut_within{runner, limits.cut_drops};
  if (limits.cut_drops) runner.cut_drops_on(limits.stop_requested);
  std::int64_t made = 0;
  while (made < limits.drops && !(limits.stop_requested && limits.stop_requested())) {
    const auto t0 = Clock::now();
    if (!runner.drop_under_way()) measure.begin_event(runner.world());
    const DropEvent event = runner.drop_one();
    if (event.cut) break;
    const DropRecord record = measure.end_event(runner.world(), event);
    const double engine_s = std::chrono::duration<double>(Clock::now() - t0).count();
    ++made;
    after_drop({event, record, engine_s});
  }
  return made;
}

}  // namespace sandpile
