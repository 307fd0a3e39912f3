// The moving disks as a struct of arrays: the force loop and the integrators touch only
// these contiguous columns. Bookkeeping of grains and springs lives in grains.hpp.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sandpile {

struct Disks {
  Eigen::Matrix2Xd position;        // m, column k is disk k
  Eigen::Matrix2Xd velocity;        // m/s
  Eigen::Matrix2Xd force;           // N, rebuilt every step
  Eigen::ArrayXd radius;            // m
  Eigen::ArrayXd mass;              // kg, ρ·π·r²
  Eigen::ArrayXd inv_mass;          // 1/kg
  std::vector<std::int32_t> grain;  // owning grain of each disk

  std::int32_t size() const { return static_cast<std::int32_t>(radius.size()); }

  // Appends one disk at rest; returns its index.
  std::int32_t append(const Eigen::Vector2d& x, double r, double m, std::int32_t grain_index);
  // Keeps the disks whose flag is true, in their order; returns the old index of each kept disk.
  std::vector<std::int32_t> compact(const std::vector<bool>& keep);
};

// Rotation exists only in scenes whose effects need it (friction): these arrays are a
// separate block owned by the simulation, so frictionless scenes carry none of them.
struct Spins {
  Eigen::ArrayXd angle;        // rad, counter-clockwise
  Eigen::ArrayXd omega;        // rad/s
  Eigen::ArrayXd torque;       // N·m
  Eigen::ArrayXd inv_inertia;  // 1/(kg·m²); I = m r²/2 for a disk

  void append(double inertia, double angle0 = 0, double omega0 = 0);
  // Spins of the disks appended to d since the last call, I = m r²/2.
  void append_new_disks(const Disks& d, double angle0, double omega0);
  void compact(const std::vector<std::int32_t>& kept);
};

}  // namespace sandpile
