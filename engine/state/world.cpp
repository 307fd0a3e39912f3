#include "engine/state/world.hpp"

#include "engine/state/byte_codec.hpp"

#include <stdexcept>

namespace sandpile {

std::vector<std::int32_t> World::remove_grains(const std::vector<bool>& remove_grain) {
  const auto n = static_cast<std::size_t>(disks.size());
  std::vector<bool> keep(n, true);
  for (std::size_t g = 0; g < grains.size(); ++g)
    if (remove_grain[g])
      for (std::int32_t k = 0; k < grains[g].disk_count; ++k)
        keep[static_cast<std::size_t>(grains[g].first_disk + k)] = false;

  // New indices of kept disks and grains, −1 for removed ones.
  std::vector<std::int32_t> new_disk(n, -1), new_grain(grains.size(), -1);
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) new_disk[k] = next++;
  std::vector<Grain> kept_grains;
  for (std::size_t g = 0; g < grains.size(); ++g) {
    if (remove_grain[g]) continue;
    new_grain[g] = static_cast<std::int32_t>(kept_grains.size());
    Grain moved = grains[g];
    moved.first_disk = new_disk[static_cast<std::size_t>(moved.first_disk)];
    kept_grains.push_back(moved);
  }
  grains = std::move(kept_grains);

  Springs kept_springs;
  for (std::size_t s = 0; s < springs.size(); ++s) {
    const auto i = new_disk[static_cast<std::size_t>(springs.first[s])];
    const auto j = new_disk[static_cast<std::size_t>(springs.second[s])];
    if (i >= 0 && j >= 0)
      kept_springs.append(i, j, springs.rest_length[s], springs.effective_mass[s]);
  }
  springs = std::move(kept_springs);
  // Springs keep their grain order, so each grain's range shifts by the springs removed before it.
  std::int32_t next_spring = 0;
  for (auto& g : grains) {
    g.first_spring = next_spring;
    next_spring += g.spring_count;
  }

  auto kept = disks.compact(keep);
  for (auto& g : disks.grain) g = new_grain[static_cast<std::size_t>(g)];
  return kept;
}

namespace {
// The checkpoint fields of a world, for both directions (byte_codec.hpp).
template <class W, class Archive>
void describe(W& w, Archive& a) {
  a.tag(0x574F524Cu);  // "WORL"
  a.eigen(w.disks.position);
  a.eigen(w.disks.velocity);
  a.eigen(w.disks.force);
  a.eigen(w.disks.radius);
  a.eigen(w.disks.mass);
  a.eigen(w.disks.inv_mass);
  a.vector(w.disks.grain);
  a.vector(w.grains);
  a.vector(w.springs.first);
  a.vector(w.springs.second);
  a.vector(w.springs.rest_length);
  a.vector(w.springs.effective_mass);
  a.value(w.time_s);
  a.value(w.grains_created);
  a.expect(static_cast<std::uint8_t>(w.platform ? 1 : 0), "platform does not match the scene");
  if (w.platform) a.object(*w.platform);
}
}  // namespace

void World::save(ByteWriter& out) const {
  SaveArchive a(out);
  describe(*this, a);
}

void World::load(ByteReader& in) {
  LoadArchive a(in);
  describe(*this, a);
}

Eigen::Matrix2Xd grain_centres(const World& world) {
  const auto& d = world.disks;
  Eigen::Matrix2Xd c(2, world.grain_count());
  for (std::int32_t g = 0; g < world.grain_count(); ++g) {
    const auto& gr = world.grains[static_cast<std::size_t>(g)];
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    double m = 0;
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k) {
      s += d.mass[k] * d.position.col(k);
      m += d.mass[k];
    }
    c.col(g) = s / m;
  }
  return c;
}

}  // namespace sandpile
