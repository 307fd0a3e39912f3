#include "sweep/cli/bench_scenes.hpp"

#include <cmath>

#include "engine/state/rng.hpp"

namespace sandpile::cli {

SceneConfig box_scene(std::int64_t disks, std::uint64_t seed, const std::string& integrator) {
  SceneConfig c;
  c.source = "bench:box";
  c.model = GrainModel::disk;
  c.effects = effect_gravity | effect_friction | effect_walls;
  c.integrator = IntegratorChoice::parse(integrator);
  c.dt_s = 2e-6;
  c.seed = seed;
  c.skin_fraction = 0.1;  // 0.3 mm, as the LAMMPS input's neighbor skin
  constexpr double r_mean = 1.5e-3, spacing = 4.2e-3, jitter = 1e-4;
  constexpr std::int64_t rows = 16;
  const std::int64_t cols = (disks + rows - 1) / rows;
  params_of<Walls>(c).width_m = static_cast<double>(cols) * spacing;
  c.grain.size_m = r_mean;
  Rng rng(seed, RngStream::bodies);
  for (std::int64_t k = 0; k < disks; ++k) {
    const auto row = k / cols, col = k % cols;
    BodySpec b;
    b.kind = BodySpec::Kind::disk;
    b.radius_m = rng.clipped_gaussian(r_mean, 0.1 * r_mean, 0.7 * r_mean, 1.3 * r_mean);
    b.position = {(static_cast<double>(col) + 0.5) * spacing + rng.uniform(-jitter, jitter),
                  (static_cast<double>(row) + 0.5) * spacing + rng.uniform(-jitter, jitter)};
    c.bodies.push_back(b);
  }
  c.run_until_s = 1.0;
  return c;
}

SceneConfig heap_scene(std::int64_t grains, std::uint64_t seed, const std::string& integrator) {
  SceneConfig c;
  c.source = "bench:heap";
  c.model = GrainModel::composite;
  c.effects = effect_gravity | effect_springs | effect_platform;
  c.integrator = IntegratorChoice::parse(integrator);
  c.seed = seed;
  c.drop.grains = grains;
  return c;
}

}  // namespace sandpile::cli
