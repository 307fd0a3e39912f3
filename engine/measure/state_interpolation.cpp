#include "engine/measure/state_interpolation.hpp"

#include <stdexcept>

namespace sandpile {

DiskStates interpolate_states(const DiskStates& a, double t0, const DiskStates& b, double t1,
                              double t) {
  if (a.position.cols() != b.position.cols() || a.velocity.cols() != b.velocity.cols())
    throw std::invalid_argument("interpolate_states: the two states hold different disks");
  if (!(t1 > t0)) throw std::invalid_argument("interpolate_states: t1 must be after t0");
  const double h = t1 - t0, s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  // Hermite basis and its derivative with respect to s.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  DiskStates out;
  out.position = h00 * a.position + h10 * h * a.velocity + h01 * b.position + h11 * h * b.velocity;
  out.velocity = (d00 * a.position + d01 * b.position) / h + d10 * a.velocity + d11 * b.velocity;
  return out;
}

}  // namespace sandpile
