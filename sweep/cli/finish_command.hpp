// How a command's exit status is settled once it has run: standard output is a file like any
// other (a full disk or /dev/full behind `> FILE` must end the command with exit 1 and the
// reason, not 0 over a truncated CSV; stdio keeps what it could not write and reports the error
// again at the last flush, so one check at exit catches a failure anywhere in the output), and
// a read stopped by Ctrl-C (sweep/store/read_interrupt.hpp) exits 128 + the signal, as shells do.
#pragma once

namespace sandpile::cli {

// Flushes std::cout and stdout. Returns `status` when everything reached the file and no read
// was interrupted; otherwise prints "sandpile: cannot write standard output: <reason>" on
// stderr and returns 1 (a status that already says failure is kept), or 128 + the signal.
int finish_command(int status);

}  // namespace sandpile::cli
