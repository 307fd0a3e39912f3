// How far the total energy of a run wanders from its initial value: with every damping off it
// should not move, so its drift measures an integrator's error over many contacts.
#pragma once

namespace sandpile {

class EnergyDrift {
 public:
  explicit EnergyDrift(double initial_J);

  void sample(double total_J);
  double initial() const { return initial_; }
  double last() const { return last_; }
  // (E_last − E_0)/|E_0|, signed: the net gain or loss.
  double final_relative() const;
  // max |E − E_0|/|E_0| over the samples: the worst excursion, which a net drift can hide.
  double max_relative() const;

 private:
  double initial_, last_, max_abs_deviation_ = 0;
};

}  // namespace sandpile
