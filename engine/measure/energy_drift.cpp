#include "engine/measure/energy_drift.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile {

EnergyDrift::EnergyDrift(double initial_J) : initial_(initial_J), last_(initial_J) {}

void EnergyDrift::sample(double total_J) {
  last_ = total_J;
  max_abs_deviation_ = std::max(max_abs_deviation_, std::abs(total_J - initial_));
}

double EnergyDrift::final_relative() const {
  return (last_ - initial_) / std::abs(initial_);
}

double EnergyDrift::max_relative() const {
  return max_abs_deviation_ / std::abs(initial_);
}

}  // namespace sandpile
