// Removal of grains that fell off the ends of a finite platform (SPEC 2.5): once a grain's
// centre of mass is below the platform and beyond its ends it can never come back, so it
// leaves the system and its mass is counted as lost. No force: the engine asks fallen() at
// every neighbour rebuild (a falling grain moves, so rebuilds keep coming while it falls).
#pragma once

#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct EdgeRemoval {
  static constexpr std::string_view name = "removal";

  // platform.kind = "finite" is checked with the other parameters (scene_file.cpp).
  static constexpr std::string_view conflict(const EffectQuery& on, GrainModel) {
    return on.has("platform") ? ""
                              : "removal needs a finite platform: add \"platform\" and set "
                                "platform.kind = \"finite\"";
  }

  // Flags the grains to remove.
  static std::vector<bool> fallen(const World& w) {
    const auto& d = w.disks;
    const auto& p = *w.platform;
    const double floor_y = -2 * p.max_radius();
    std::vector<bool> out(w.grains.size(), false);
    for (std::size_t g = 0; g < w.grains.size(); ++g) {
      const auto& gr = w.grains[g];
      Eigen::Vector2d cm = Eigen::Vector2d::Zero();
      double m = 0;
      for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k) {
        cm += d.mass[k] * d.position.col(k);
        m += d.mass[k];
      }
      cm /= m;
      out[g] = cm.y() < floor_y && (cm.x() < p.left_edge() || cm.x() > p.right_edge());
    }
    return out;
  }
};

}  // namespace sandpile
