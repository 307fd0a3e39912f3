#include "engine/scene/pair_kinds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/integrate/step_choice.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/state/grain_builder.hpp"

namespace sandpile {

double min_size(const GrainParams& g) {
  const double sd = g.relative_spread * g.size_m;
  return std::max(g.size_m - g.clip_sigmas * sd, 0.05 * g.size_m);
}

double max_size(const GrainParams& g) {
  return g.size_m + g.clip_sigmas * g.relative_spread * g.size_m;
}

namespace {

SceneMasses scene_masses(const SceneConfig& c) {
  const double rho = c.material.density;
  constexpr double inf = std::numeric_limits<double>::infinity();
  SceneMasses m{inf, inf, inf, inf};
  auto consider_grain = [&](double side, double l_over_r) {
    const double r = side / l_over_r;
    const double m_c = disk_mass(r, rho), m_m = disk_mass(centre_radius(side, r), rho);
    m.lightest_disk = std::min({m.lightest_disk, m_c, m_m});
    m.lightest_spring_pair = std::min({m.lightest_spring_pair, m_c / 2, m_c * m_m / (m_c + m_m)});
    if (m_c < m.corner) {
      m.corner = m_c;
      m.centre = m_m;
    }
  };
  if (c.drops()) {
    if (c.model == GrainModel::composite) {
      // Both the smallest and the largest L matter: the centre disk shrinks with L too.
      consider_grain(min_size(c.grain), c.grain.l_over_r);
    } else {
      m.lightest_disk = std::min(m.lightest_disk, disk_mass(min_size(c.grain), rho));
    }
  }
  for (const auto& b : c.bodies) {
    if (b.kind == BodySpec::Kind::disk)
      m.lightest_disk = std::min(m.lightest_disk, disk_mass(b.radius_m, rho));
    else
      consider_grain(b.side_m, b.l_over_r);
  }
  return m;
}

}  // namespace

std::vector<PairKind> pair_kinds(const SceneConfig& c) {
  const SceneMasses masses = scene_masses(c);
  std::vector<PairKind> kinds;
  if (!std::isfinite(masses.lightest_disk)) return kinds;
  AllEffects::for_each([&]<class E>() {
    if constexpr (requires { E::add_pair_kinds(c, masses, kinds); })
      if (effect_on<E>(c.effects)) E::add_pair_kinds(c, masses, kinds);
  });
  return kinds;
}

StepChoice scene_step(const SceneConfig& c) {
  const auto kinds = pair_kinds(c);
  if (kinds.empty())
    throw SceneError(c.source, 0, "", "the scene has no bodies and drops no grains");
  try {
    return choose_dt(c.integrator, kinds, c.dt_s, c.steps_per_contact);
  } catch (const std::invalid_argument& e) {
    throw SceneError(c.source, 0, "scene.dt", e.what());
  }
}

double scene_dt(const SceneConfig& c) {
  return scene_step(c).dt_s;
}

}  // namespace sandpile
