// The rough floor: a row of fixed disks with Gaussian radii, centres on y = 0, neighbours
// touching (SPEC 2.5). An infinite platform grows at its ends as the pile spreads; a finite
// one has a fixed length and grains falling past its ends are removed (EdgeRemoval).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "engine/state/rng.hpp"

namespace sandpile {

struct PlatformParams {
  bool finite = false;
  double length_m = 0.820;            // P, used when finite (paper: 820 mm ≈ 273 L)
  double mean_radius_m = 3e-3;        // r̄_p = mean L (SPEC 2.4)
  double relative_spread = 0.1;       // σ/mean of the Gaussian radii
  double initial_half_width_m = 0.1;  // infinite platform: starting half width, grows later
};

class Platform {
 public:
  Platform(const PlatformParams& params, double centre_x_m, Rng rng);

  // Sorted by x. Fixed: never integrated.
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& radius() const { return radius_; }
  std::size_t size() const { return x_.size(); }
  double max_radius() const { return max_radius_; }
  bool finite() const { return params_.finite; }
  double left_edge() const { return x_.front() - radius_.front(); }
  double right_edge() const { return x_.back() + radius_.back(); }

  // Infinite platform: extend so that [lo, hi] is covered with a margin. Returns true if
  // disks were added (the neighbour lists must then be rebuilt).
  bool cover(double lo_m, double hi_m);

  // First index whose disk centre is at x ≥ lo (binary search).
  std::size_t lower_index(double lo_m) const;

  const Rng& rng() const { return rng_; }

  // Checkpoint state: the disks and the generator that grows the platform.
  void save(class ByteWriter& out) const;
  void load(class ByteReader& in);

 private:
  template <class Self, class Archive>
  static void describe(Self& p, Archive& a);
  double draw_radius();
  void add_right();
  void add_left();

  PlatformParams params_;
  Rng rng_;
  std::vector<double> x_, radius_;
  double max_radius_ = 0;
};

}  // namespace sandpile
