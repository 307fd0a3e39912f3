#include "engine/measure/grow_pile.hpp"

#include <chrono>

namespace sandpile {

std::int64_t grow_pile(Runner& runner, DropMeasurement& measure, const GrowLimits& limits,
                       const std::function<void(const GrownDrop&)>& after_drop) {
  using Clock = std::chrono::steady_clock;
  std::int64_t made = 0;
  while (made < limits.drops && !(limits.stop_requested && limits.stop_requested())) {
    const auto t0 = Clock::now();
    measure.begin_event(runner.world());
    const DropEvent event = runner.drop_one();
    const DropRecord record = measure.end_event(runner.world(), event);
    const double engine_s = std::chrono::duration<double>(Clock::now() - t0).count();
    ++made;
    after_drop({event, record, engine_s});
  }
  return made;
}

}  // namespace sandpile
