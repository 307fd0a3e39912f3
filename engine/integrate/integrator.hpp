// The integrator of a scene: Gear predictor–corrector (3–6 values for translation, 3–6 for
// rotation; 6 and 4 by default, as in the paper) or velocity Verlet as a reference. Chosen
// per scene at run time; the choice is dispatched once per step, never per disk or pair.
#pragma once

#include <string>
#include <string_view>

#include "engine/integrate/gear.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/disks.hpp"

namespace sandpile {

enum class IntegratorKind { gear, verlet };

struct IntegratorChoice {
  IntegratorKind kind = IntegratorKind::gear;
  int translation_values = 6;  // Gear q for positions
  int rotation_values = 4;     // Gear q for spins

  // "gear3" … "gear6" or "verlet"; throws std::invalid_argument otherwise.
  static IntegratorChoice parse(std::string_view name, int rotation_values = 4);
  std::string name() const;
};

class Integrator {
 public:
  Integrator(IntegratorChoice choice, double dt_s);

  const IntegratorChoice& choice() const { return choice_; }
  double dt() const { return dt_; }

  // Keeps the history sized to the disks (new disks start with zero higher derivatives: the
  // first corrector sets r_2 from their force).
  void resize(std::int32_t disks, bool with_spins);
  void compact(const std::vector<std::int32_t>& kept);

  // Gear: Taylor prediction of positions, velocities and higher derivatives. Verlet: half
  // kick with the last forces and drift. Forces are then evaluated at the predicted state.
  // Only the disks of `moving` (AllDisks, or the awake ListedDisks) are integrated; `spins` is
  // null in scenes without rotation.
  template <class Moving>
  void predict(Disks& d, Spins* spins, const Moving& moving);
  // Gear: correction from the new accelerations. Verlet: the second half kick.
  template <class Moving>
  void correct(Disks& d, Spins* spins, const Moving& moving);
  // Restarts a disk from rest (it fell asleep).
  void zero_history(std::int32_t disk);

  GearHistory& translation_history() { return translation_; }
  GearHistory& rotation_history() { return rotation_; }
  const GearHistory& translation_history() const { return translation_; }
  const GearHistory& rotation_history() const { return rotation_; }

 private:
  IntegratorChoice choice_;
  double dt_;
  GearHistory translation_, rotation_;
};

}  // namespace sandpile
