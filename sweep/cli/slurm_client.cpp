// Child processes through posix_spawnp with their output on a pipe; the Slurm client tools
// are found on PATH like a user's shell would.
#include "sweep/cli/slurm_client.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sandpile::cli {

namespace {

struct ProgramResult {
  int exit_code = -1;  // -1: killed by a signal
  std::string out, err;
};

std::string read_all(int fd) {
  std::string text;
  std::array<char, 4096> buffer{};
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) {
      text.append(buffer.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return text;
    }
  }
}

ProgramResult run_program(const std::vector<std::string>& args) {
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (const int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  std::vector<std::string> text = args;
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    throw std::runtime_error(
        fmt::format("cannot start {}: {}; is this a Slurm login node (the client tools on PATH)?",
                    args[0], std::strerror(rc)));
  }
  ProgramResult result;
  // sbatch and squeue print little, so reading stdout to its end before stderr cannot block.
  result.out = read_all(out_pipe[0]);
  result.err = read_all(err_pipe[0]);
  ::close(out_pipe[0]);
  ::close(err_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string sbatch(const std::vector<std::string>& args) {
  std::vector<std::string> command{"sbatch", "--parsable"};
  command.insert(command.end(), args.begin(), args.end());
  const ProgramResult r = run_program(command);
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = trimmed(r.out.substr(0, r.out.find(';')));
  if (r.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error(fmt::format("`{}` failed (exit status {}): {}",
                                         fmt::join(command, " "), r.exit_code,
                                         trimmed(r.err + r.out)));
  }
  return id;
}

std::vector<std::string> jobs_in_queue(const std::vector<std::string>& job_ids) {
  std::vector<std::string> queued;
  for (const std::string& id : job_ids) {
    const ProgramResult r = run_program({"squeue", "--noheader", "--jobs", id, "--format", "%i"});
    if (r.exit_code == 0 && !trimmed(r.out).empty()) queued.push_back(id);
  }
  return queued;
}

}  // namespace sandpile::cli
