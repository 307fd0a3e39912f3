// What an effect's hook may touch of a running Simulation (engine/effects/effect.hpp): the
// world, spins, integrator and neighbour lists, the scene, and the removal of grains; not the
// simulation's other members, and not another effect's state.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/integrate/integrator.hpp"
#include "engine/neighbors/verlet_list.hpp"
#include "engine/scene/scene_config.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

template <class Sim>
class SimulationStage {
 public:
  explicit SimulationStage(Sim& s) : s_(s) {}
  World& world() { return s_.world_; }
  Spins* spins() { return s_.spin_ptr(); }
  Integrator& integrator() { return s_.integrator_; }
  VerletList& neighbors() { return s_.neighbors_; }
  const SceneConfig& config() const { return s_.config_; }
  std::int64_t step() const { return s_.steps_; }
  static constexpr bool has(std::string_view effect) { return Sim::Scene::has_named(effect); }
  // Removes the flagged grains from the world, the integrator and every effect's state.
  void remove_grains(const std::vector<bool>& flags) { s_.remove_grains(flags); }

 private:
  Sim& s_;
};

}  // namespace sandpile
