// The explicit-body protocol's bodies: a disk or a composite grain placed by the scene file
// ([[body]]) with its position, velocity, orientation and spin.
#pragma once

#include "engine/scene/scene_config.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

// Appends the body's grain; its disks move as one rigid body (spins are the caller's).
void add_body(World& world, const BodySpec& body, double density);

}  // namespace sandpile
