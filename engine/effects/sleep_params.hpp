// The parameters of sleeping (sleeping.hpp), read from the scene file's [sleep] table. Why the
// defaults are what they are: studies/sleeping/README.md, "The parameters and why".
#pragma once

#include <cstdint>

namespace sandpile {

struct SleepParams {
  double sleep_speed_m_s = 2e-3;  // a grain whose disks are all slower than this …
  double sleep_time_s = 4e-3;     // … for this long falls asleep
  double wake_speed_m_s = 1e-2;   // an awake disk closing on a sleeping one faster wakes it
  double leave_speed_m_s = 5e-2;  // … and one leaving it faster (its support moving away)
  double slide_speed_m_s = 1e-2;  // … and one sliding along it faster
  // A normal force above this × the sleeping grain's weight wakes it too; 0 = off.
  double wake_force_factor = 0;
  // A drop is settled only when every sleeper's contacts push it up by at least this × its
  // weight; the others wake. 0 = off.
  double support_fraction = 0.5;
  // Only a grain whose net force and torque are within this × its weight (× its size) falls
  // asleep, and sleepers out of balance at the end of a drop wake for the rest of it. 0 = off.
  double balance_fraction = 0;
  // Every this many drops, when the drop is about to be called settled, every sleeper wakes
  // (the refresh); 0 = off.
  std::int64_t wake_all_every = 5;
  double refresh_time_s = 0.05;  // after a refresh nothing falls asleep for this long
};

}  // namespace sandpile
