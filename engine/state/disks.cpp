#include "engine/state/disks.hpp"

namespace sandpile {

namespace {
template <class Array>
void append_value(Array& a, double v) {
  const auto n = a.size();
  a.conservativeResize(n + 1);
  a[n] = v;
}

template <class Array>
void gather(Array& a, const std::vector<std::int32_t>& kept) {
  Array out(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) out[static_cast<Eigen::Index>(k)] = a[kept[k]];
  a = std::move(out);
}

void gather_columns(Eigen::Matrix2Xd& m, const std::vector<std::int32_t>& kept) {
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = m.col(kept[k]);
  m = std::move(out);
}
}  // namespace

std::int32_t Disks::append(const Eigen::Vector2d& x, double r, double m, std::int32_t grain_index) {
  const auto n = static_cast<Eigen::Index>(size());
  position.conservativeResize(2, n + 1);
  velocity.conservativeResize(2, n + 1);
  force.conservativeResize(2, n + 1);
  position.col(n) = x;
  velocity.col(n).setZero();
  force.col(n).setZero();
  append_value(radius, r);
  append_value(mass, m);
  append_value(inv_mass, 1.0 / m);
  grain.push_back(grain_index);
  return static_cast<std::int32_t>(n);
}

std::vector<std::int32_t> Disks::compact(const std::vector<bool>& keep) {
  std::vector<std::int32_t> kept;
  for (std::int32_t k = 0; k < size(); ++k)
    if (keep[static_cast<std::size_t>(k)]) kept.push_back(k);
  gather_columns(position, kept);
  gather_columns(velocity, kept);
  gather_columns(force, kept);
  gather(radius, kept);
  gather(mass, kept);
  gather(inv_mass, kept);
  std::vector<std::int32_t> g;
  g.reserve(kept.size());
  for (auto k : kept) g.push_back(grain[static_cast<std::size_t>(k)]);
  grain = std::move(g);
  return kept;
}

void Spins::append(double inertia, double angle0, double omega0) {
  append_value(angle, angle0);
  append_value(omega, omega0);
  append_value(torque, 0.0);
  append_value(inv_inertia, 1.0 / inertia);
}

void Spins::append_new_disks(const Disks& d, double angle0, double omega0) {
  for (auto k = static_cast<std::int32_t>(omega.size()); k < d.size(); ++k)
    append(0.5 * d.mass[k] * d.radius[k] * d.radius[k], angle0, omega0);
}

void Spins::compact(const std::vector<std::int32_t>& kept) {
  gather(angle, kept);
  gather(omega, kept);
  gather(torque, kept);
  gather(inv_inertia, kept);
}

}  // namespace sandpile
