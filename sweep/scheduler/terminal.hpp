// Whether stderr is a terminal that takes cursor escape codes: not a pipe or file (logs, CI,
// Slurm), and not TERM=dumb (Emacs shells, some IDE consoles), which print them as garbage.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string_view>

namespace sandpile {

inline bool escape_codes_allowed(bool is_terminal, const char* term) {
  return is_terminal && term != nullptr && std::string_view(term) != "" &&
         std::string_view(term) != "dumb";
}

inline bool stderr_takes_escape_codes() {
  return escape_codes_allowed(::isatty(STDERR_FILENO) == 1, std::getenv("TERM"));
}

}  // namespace sandpile
