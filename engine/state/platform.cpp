#include "engine/state/platform.hpp"

#include "engine/state/byte_codec.hpp"

#include <algorithm>
#include <stdexcept>

namespace sandpile {

Platform::Platform(const PlatformParams& params, double centre_x_m, Rng rng)
    : params_(params), rng_(std::move(rng)) {
  if (params.mean_radius_m <= 0) throw std::invalid_argument("platform radius must be positive");
  const double half = params.finite ? params.length_m / 2 : params.initial_half_width_m;
  x_.push_back(centre_x_m);
  radius_.push_back(draw_radius());
  max_radius_ = radius_.back();
  // Grow outwards from the centre until the requested extent is covered; a finite platform
  // ends with the last disk whose edge stays inside the length P.
  while (right_edge() < centre_x_m + half) add_right();
  while (left_edge() > centre_x_m - half) add_left();
  if (params.finite) {
    while (x_.size() > 1 && right_edge() > centre_x_m + half) {
      x_.pop_back();
      radius_.pop_back();
    }
    while (x_.size() > 1 && left_edge() < centre_x_m - half) {
      x_.erase(x_.begin());
      radius_.erase(radius_.begin());
    }
    max_radius_ = *std::max_element(radius_.begin(), radius_.end());
  }
}

double Platform::draw_radius() {
  const double m = params_.mean_radius_m;
  const double sd = params_.relative_spread * m;
  return rng_.clipped_gaussian(m, sd, std::max(m - 3 * sd, 0.05 * m), m + 3 * sd);
}

void Platform::add_right() {
  const double r = draw_radius();
  x_.push_back(x_.back() + radius_.back() + r);
  radius_.push_back(r);
  max_radius_ = std::max(max_radius_, r);
}

void Platform::add_left() {
  const double r = draw_radius();
  x_.insert(x_.begin(), x_.front() - radius_.front() - r);
  radius_.insert(radius_.begin(), r);
  max_radius_ = std::max(max_radius_, r);
}

bool Platform::cover(double lo_m, double hi_m) {
  if (params_.finite) return false;
  const double margin = 20 * params_.mean_radius_m;
  bool grown = false;
  while (right_edge() < hi_m + margin) add_right(), grown = true;
  while (left_edge() > lo_m - margin) add_left(), grown = true;
  return grown;
}

std::size_t Platform::lower_index(double lo_m) const {
  return static_cast<std::size_t>(std::lower_bound(x_.begin(), x_.end(), lo_m) - x_.begin());
}

template <class Self, class Archive>
void Platform::describe(Self& p, Archive& a) {
  a.vector(p.x_);
  a.vector(p.radius_);
  a.value(p.max_radius_);
  if constexpr (Archive::saving) {
    a.vector(p.rng_.state());
  } else {
    std::vector<unsigned char> state;
    a.vector(state);
    p.rng_.set_state(state);
  }
}

void Platform::save(ByteWriter& out) const {
  SaveArchive a(out);
  describe(*this, a);
}

void Platform::load(ByteReader& in) {
  LoadArchive a(in);
  describe(*this, a);
}

}  // namespace sandpile
