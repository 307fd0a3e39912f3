// The thread pool of `sandpile run`: each worker claims a run, executes it single-threaded and
// records the outcome, until no run is left or a stop is requested. All writes go through the
// one ResultStore connection, which serialises them.
#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <thread>
#include <vector>

#include "sweep/scheduler/owner_id.hpp"
#include "sweep/scheduler/scheduler.hpp"
#include "sweep/scheduler/stop_signal.hpp"
#include "sweep/scheduler/store_sink.hpp"
#include "sweep/scheduler/sweep_context.hpp"

namespace sandpile::scheduler {

namespace {

void work(SweepContext& context, const std::string& owner) {
  while (!StopSignal::requested()) {
    auto claimed = context.claim(owner);
    if (!claimed) return;
    const auto& [claim, plan] = *claimed;
    const auto lost = context.leases().keep(claim.run_id, owner);
    try {
      StoreSink sink(context.store(), claim.run_id, owner, context.progress());
      const std::optional<store::Checkpoint> checkpoint =
          context.store().load_checkpoint(claim.run_id);
      std::optional<std::span<const std::byte>> state;
      if (checkpoint) state = checkpoint->state;
      const RunOutcome outcome = execute_run(*plan, context.executor_options(), state, sink, [&] {
        return StopSignal::requested() || lost->load();
      });
      context.leases().forget(claim.run_id);
      context.record(claim, owner, outcome, lost->load());
    } catch (const store::StoreError& e) {
      // The file refused a write of this run (lease lost meanwhile, disk full): the run stays
      // with whoever holds it, or is taken over when its lease expires.
      context.leases().forget(claim.run_id);
      context.progress().run_released(claim.run_id);
      fmt::print(stderr, "sandpile run: run {} ({}) left unfinished: {}\n", claim.run_id,
                 plan->label, e.what());
    }
  }
}

}  // namespace

SweepSummary run_sweep(const sweep::Study& study, const SchedulerOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  StopSignal stop;
  SweepContext context(study, options);
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  {
    ProgressDisplay display(context.progress(), options.quiet, options.progress_interval);
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
    for (int k = 0; k < threads; ++k) {
      workers.emplace_back([&, k] {
        try {
          work(context, owner_id(fmt::format("w{}", k)));
        } catch (...) {
          // Stops the others after their current drop, so one broken file does not leave
          // the rest of the pool running against it.
          errors[static_cast<std::size_t>(k)] = std::current_exception();
          StopSignal::request(SIGTERM);
        }
      });
    }
    for (std::thread& worker : workers) worker.join();
    for (const std::exception_ptr& error : errors) {
      if (error) std::rethrow_exception(error);
    }
  }
  SweepSummary summary;
  context.tally(summary);
  summary.workers = threads;
  summary.stop_signal = StopSignal::signal_number();
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace sandpile::scheduler
