// What a drop event loses at the ends of a finite platform (EdgeRemoval's state): grains, mass, and
// where the dropped grain went when grains before it were removed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/state/world.hpp"

namespace sandpile {

struct GrainLoss {
  std::int64_t grains = 0;
  double mass_kg = 0;
  std::int32_t dropped_grain = -1;  // index of the grain of the current drop event, −1 if lost

  void start(std::int32_t dropped) { *this = {0, 0.0, dropped}; }
  // Before World::remove_grains(fallen).
  void count(const World& w, const std::vector<bool>& fallen) {
    for (std::size_t g = 0; g < fallen.size(); ++g)
      if (fallen[g]) {
        ++grains;
        mass_kg += w.grains[g].mass_kg;
      }
    if (dropped_grain < 0) return;
    const auto before = std::count(fallen.begin(), fallen.begin() + dropped_grain, true);
    dropped_grain = fallen[static_cast<std::size_t>(dropped_grain)]
                        ? -1
                        : dropped_grain - static_cast<std::int32_t>(before);
  }
};

}  // namespace sandpile
