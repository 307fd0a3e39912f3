#include "engine/measure/restitution.hpp"

#include <cmath>
#include <limits>

#include "engine/integrate/time_step.hpp"

namespace sandpile {

double analytic_restitution(const Material& material, double effective_mass_kg) {
  const PairKind pair{"", material.normal_stiffness, material.normal_damping, effective_mass_kg};
  const double beta = material.normal_damping / 2;
  if (!(pair.omega0() > beta)) return 0;
  return std::exp(-beta * pair.contact_time());
}

double measured_restitution(const TwoDiskMotion& m) {
  const Eigen::Vector2d axis = m.x2 - m.x1;
  const double distance = axis.norm();
  if (!(distance > 0)) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector2d n = axis / distance;
  // Approaching means the gap closes: (v2 − v1)·n < 0.
  const double before = (m.v2_before - m.v1_before).dot(n);
  if (!(before < 0)) return std::numeric_limits<double>::quiet_NaN();
  return -(m.v2_after - m.v1_after).dot(n) / before;
}

}  // namespace sandpile
