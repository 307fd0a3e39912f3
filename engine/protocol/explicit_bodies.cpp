#include "engine/protocol/explicit_bodies.hpp"

#include "engine/state/grain_builder.hpp"

namespace sandpile {

void add_body(World& world, const BodySpec& b, double density) {
  if (b.kind == BodySpec::Kind::disk)
    add_round_grain(world, b.position, b.radius_m, density, b.velocity);
  else
    add_composite_grain(
        world,
        {b.position, b.side_m, b.side_m / b.l_over_r, b.angle_rad, b.velocity, b.omega_rad_s},
        density);
}

}  // namespace sandpile
