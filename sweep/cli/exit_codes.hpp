// The exit statuses of `sandpile`, one table for every subcommand, for scripts, workflow
// engines and the batch-system wrappers that decide from them whether to go on, resubmit or
// stop. README ("Exit status") and `sandpile --help` list the same values.
#pragma once

namespace sandpile::cli::exit_code {

inline constexpr int ok = 0;     // done; for `run`: every run in scope is done
inline constexpr int error = 1;  // bad input (study, scene, store file), I/O, refusal by the store
inline constexpr int usage = 2;  // the command line: unknown subcommand or option, bad value
inline constexpr int runs_failed = 3;      // `run`: some runs of the scope are failed
inline constexpr int runs_incomplete = 4;  // `run`: none failed, but some are pending or running
                                           // (another process holds them, or a stop came)
inline constexpr int not_confirmed = 5;    // `run` over the cost limit without --force, `forget`
                                           // without --yes: nothing was changed
// Stopped by SIGINT or SIGTERM after checkpointing: 128 + the signal (130, 143), as shells do.
inline constexpr int signal_base = 128;
inline constexpr int interrupted_by_sigint = signal_base + 2;    // SIGINT on every POSIX system
inline constexpr int interrupted_by_sigterm = signal_base + 15;  // SIGTERM likewise

// One paragraph for --help footers.
inline constexpr const char* help_text =
    "Exit status: 0 done (run: every run in scope done); 1 error (bad study, scene or store "
    "file); 2 usage error; 3 some runs failed; 4 runs left pending or running; 5 not confirmed "
    "(run: --force, forget: --yes); 128+N stopped by signal N (130 SIGINT, 143 SIGTERM).";

}  // namespace sandpile::cli::exit_code
