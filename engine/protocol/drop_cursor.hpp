// Where a drop event under way stands between two of its steps: what the drop loop
// (drop_and_relax.hpp) keeps beyond the engine's state. Kept by the simulation while the drop
// runs, so that a drop cut short continues from the same step, and in a checkpoint taken inside
// a drop (SPK3, simulation_state.hpp), so that the resumed drop ends as if it had never stopped.
#pragma once

#include <cstdint>

namespace sandpile {

struct DropCursor {
  std::int32_t grain = -1;        // index of the dropped grain at its release
  std::int64_t drop = 0;          // 1-based
  double energy_budget_j = 0;     // the energy guard's budget, taken at the release
  double release_time_s = 0;      // simulated time of the release
  std::int64_t release_step = 0;  // the engine's step count at the release
  double quiet_since_s = -1;      // since when every disk has been slower than v_rest; −1: moving
  std::int64_t batch_steps = 0;   // steps made of the current rest-check interval
  double disk_steps = 0;          // Σ over the drop's steps of the disks integrated
  double wall_s = 0;              // wall time spent on the drop before it was cut

  // The fields in checkpoint order (byte_codec.hpp's archives); C is DropCursor or const.
  template <class C, class Archive>
  static void describe(C& c, Archive& a) {
    a.tag(0x44524F50u);  // "DROP"
    a.value(c.grain);
    a.value(c.drop);
    a.value(c.energy_budget_j);
    a.value(c.release_time_s);
    a.value(c.release_step);
    a.value(c.quiet_since_s);
    a.value(c.batch_steps);
    a.value(c.disk_steps);
    a.value(c.wall_s);
  }
};

}  // namespace sandpile
