// SIGINT/SIGTERM for a sweep: the first asks every worker to checkpoint its run where it
// stands, inside the drop under way, and stop (within about a second); a second one exits at
// once (work since the last checkpoint is lost, nothing committed is). Process-wide, so one
// StopSignal at a time.
#pragma once

#include <csignal>

namespace sandpile::scheduler {

class StopSignal {
 public:
  StopSignal();   // installs the handlers
  ~StopSignal();  // restores the previous ones
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  static bool requested();
  static int signal_number();  // the first signal received, 0 if none
  // For tests and for rank 0 telling itself to stop: as if a signal had arrived.
  static void request(int signal);

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

}  // namespace sandpile::scheduler
