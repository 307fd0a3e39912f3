// The exit statuses of `sandpile run`, named once: the run command returns them and the job
// scripts `sandpile submit` writes test for them, so a change here changes both.
#pragma once

#include <csignal>

namespace sandpile::cli::run_exit {

inline constexpr int all_done = 0;     // every run in scope is done
inline constexpr int usage_error = 2;  // bad command line (CLI11's own code)
inline constexpr int runs_failed = 3;  // some runs failed; `status` lists them

// Stopped by a signal after checkpointing: the same command resumes.
constexpr int interrupted_by(int signal) {
  return 128 + signal;
}
inline constexpr int interrupted_by_sigint = interrupted_by(SIGINT);
inline constexpr int interrupted_by_sigterm = interrupted_by(SIGTERM);

}  // namespace sandpile::cli::run_exit
