// The PileSnapshot of a world: a copy of what pictures, VTK files and the store need.
#pragma once

#include <cstdint>

#include "engine/state/pile_snapshot.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

PileSnapshot snapshot_of(const World& world, const Spins* spins, std::int64_t drops);

}  // namespace sandpile
