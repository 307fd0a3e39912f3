#include "engine/state/snapshot_of.hpp"

namespace sandpile {

PileSnapshot snapshot_of(const World& world, const Spins* spins, std::int64_t drops) {
  PileSnapshot s;
  const auto& d = world.disks;
  s.drop = drops;
  s.time_s = world.time_s;
  const auto n = static_cast<std::size_t>(d.size());
  s.x_m.reserve(n);
  s.y_m.reserve(n);
  for (std::int32_t k = 0; k < d.size(); ++k) {
    s.x_m.push_back(d.position(0, k));
    s.y_m.push_back(d.position(1, k));
    s.radius_m.push_back(d.radius[k]);
    s.vx_m_s.push_back(d.velocity(0, k));
    s.vy_m_s.push_back(d.velocity(1, k));
  }
  s.grain = d.grain;
  if (spins) s.omega_rad_s.assign(spins->omega.begin(), spins->omega.end());
  if (world.platform) {
    const auto& p = *world.platform;
    s.platform_x_m = p.x();
    s.platform_y_m.assign(p.size(), 0.0);
    s.platform_radius_m = p.radius();
    if (p.finite()) {
      s.platform_left_m = p.left_edge();
      s.platform_right_m = p.right_edge();
    }
  }
  return s;
}

}  // namespace sandpile
