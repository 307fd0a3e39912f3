// Removal of grains that fell off the ends of a finite platform (SPEC 2.5): once a grain's
// centre of mass is below the platform and beyond its ends it can never come back, so it
// leaves the system and its mass is counted as lost. No force: at every neighbour rebuild (a
// falling grain moves, so rebuilds keep coming while it falls) the fallen grains go, and the
// drop's tally (GrainLoss) counts them.
#pragma once

#include <algorithm>
#include <string_view>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/effects/grain_loss.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

struct EdgeRemoval {
  static constexpr std::string_view name = "removal";

  static constexpr std::string_view conflict(const EffectQuery& on, GrainModel) {
    return on.has("platform") ? ""
                              : "removal needs a finite platform: add \"platform\" and set "
                                "platform.kind = \"finite\"";
  }
  // The other half of the rule above, which the effect set alone cannot tell.
  template <class Config>
  static ParamError check(const Config& c) {
    if (c.effect_params.template get<PlatformParams>("platform").finite) return {};
    return {"platform.kind", "\"finite\" when the removal effect is on"};
  }

  using State = GrainLoss;
  template <class Stage>
  static void begin_drop(State& loss, Stage&, std::int64_t, std::int32_t dropped_grain) {
    loss.start(dropped_grain);
  }
  template <class Stage>
  static bool after_rebuild(State& loss, Stage& st) {
    const auto gone = fallen(st.world());
    if (std::find(gone.begin(), gone.end(), true) == gone.end()) return false;
    loss.count(st.world(), gone);
    st.remove_grains(gone);
    return true;
  }
  template <class Stage>
  static void end_drop(const State& loss, Stage&, GrainLoss& tally) {
    tally = loss;
  }
  // Inside a drop, the tally so far (between drops it is begun afresh).
  template <class St, class Archive>
  static void describe_drop(St& loss, Archive& a) {
    a.value(loss.grains);
    a.value(loss.mass_kg);
    a.value(loss.dropped_grain);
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
