// Everything the force laws read that is not rotation state: disks, grains, springs and the
// platform. Scene-independent, so measurements and renderers take a World.
#pragma once

#include <optional>
#include <vector>

#include "engine/state/disks.hpp"
#include "engine/state/grains.hpp"
#include "engine/state/platform.hpp"

namespace sandpile {

struct World {
  Disks disks;
  std::vector<Grain> grains;
  Springs springs;
  std::optional<Platform> platform;
  double time_s = 0;
  std::int64_t grains_created = 0;  // source of Grain::id

  std::int32_t grain_count() const { return static_cast<std::int32_t>(grains.size()); }
  // Removes the flagged grains with their disks and springs, keeping the order of the rest.
  // Returns the kept old disk indices (for the simulation's own per-disk arrays).
  std::vector<std::int32_t> remove_grains(const std::vector<bool>& remove_grain);

  void save(class ByteWriter& out) const;
  void load(class ByteReader& in);  // the platform must already exist when the scene has one
};

// Grain centres of mass, indexed like world.grains.
Eigen::Matrix2Xd grain_centres(const World& world);

}  // namespace sandpile
