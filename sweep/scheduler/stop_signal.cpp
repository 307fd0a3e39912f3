// Signal handlers that only touch lock-free atomics and write(2), the async-signal-safe part.
#include "sweep/scheduler/stop_signal.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>

namespace sandpile::scheduler {

namespace {

std::atomic<int> first_signal{0};
std::atomic<int> signals_received{0};
static_assert(std::atomic<int>::is_always_lock_free);

void write_message(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, text, n);
}

extern "C" void on_stop_signal(int signal) {
  if (signals_received.fetch_add(1) == 0) {
    first_signal.store(signal);
    write_message(
        "\nsandpile: stopping: checkpointing each run where it stands, inside its drop "
        "(signal again to exit at once)\n");
    return;
  }
  write_message("\nsandpile: exiting at once; work since the last checkpoint is lost\n");
  std::_Exit(128 + signal);
}

}  // namespace

StopSignal::StopSignal() {
  first_signal.store(0);
  signals_received.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // SQLite and MPI calls are not interrupted halfway
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

bool StopSignal::requested() {
  return signals_received.load() > 0;
}

int StopSignal::signal_number() {
  return first_signal.load();
}

void StopSignal::request(int signal) {
  if (signals_received.fetch_add(1) == 0) first_signal.store(signal);
}

}  // namespace sandpile::scheduler
