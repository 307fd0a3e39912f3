#include "sweep/cli/finish_command.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "sweep/cli/exit_codes.hpp"
#include "sweep/store/read_interrupt.hpp"

namespace sandpile::cli {

int finish_command(int status) {
  if (const int signal = store::read_interrupted_by(); signal != 0 && status != exit_code::ok)
    status = exit_code::signal_base + signal;
  // stdio first, for its errno: std::cout (synchronised with stdio, no buffer of its own) would
  // flush stdout itself, and a second flush of a buffer that failed once reports nothing.
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int reason = errno;
  std::cout.flush();
  if (flushed && !std::ferror(stdout) && std::cout.good()) return status;
  // An earlier write may have failed with an empty buffer left: then errno is gone.
  const std::string why =
      !flushed && reason != 0 ? std::strerror(reason) : std::string("an earlier write failed");
  fmt::print(stderr, "sandpile: cannot write standard output: {}; what it shows is incomplete\n",
             why);
  return status == exit_code::ok ? exit_code::error : status;
}

}  // namespace sandpile::cli
