// The sleepers' balance check run on its own, for the tests of the wake rules.
#pragma once

#include <algorithm>
#include <vector>

#include "engine/effects/sleep_state.hpp"
#include "engine/state/material.hpp"

namespace sandpile::test {

// Puts every grain of `w` to sleep and runs the settle check with `params`; returns who woke.
inline std::vector<bool> woken_by_check(World w, const SleepParams& params) {
  SleepState state(params, 9.81);
  state.grow(w);
  std::fill(state.grain_asleep().begin(), state.grain_asleep().end(), 1);
  state.rebuild_lists(w);
  state.wake_unbalanced(w, nullptr, Material{}.normal_stiffness, false);
  std::vector<bool> out;
  for (const auto a : state.grain_asleep()) out.push_back(a == 0);
  return out;
}

}  // namespace sandpile::test
