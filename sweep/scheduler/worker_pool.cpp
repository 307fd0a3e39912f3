// The thread pool of `sandpile run`: each worker claims a run, executes it single-threaded and
// records the outcome, until no run is left or a stop is requested. All writes go through the
// one ResultStore connection, which serialises them.
#include <fmt/format.h>

#include <algorithm>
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

// After the store refused a write of a run: its lease ended, or why that failed too.
std::string end_lease(store::ResultStore& store, const std::string& run_id,
                      const std::string& owner) {
  try {
    store.release_run(run_id, owner);
    return "the run is pending again (from its last stored checkpoint, if any)";
  } catch (const std::exception& e) {
    return fmt::format(
        "ending its lease failed as well ({}); the next `sandpile run` on this "
        "host frees it at once, one elsewhere once the lease expires",
        e.what());
  }
}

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
    } catch (const store::LeaseLost& e) {
      // Another process took the run over after a stall: it is theirs to finish.
      context.leases().forget(claim.run_id);
      context.progress().run_released(claim.run_id);
      fmt::print(stderr, "sandpile run: run {} ({}) left to the process that holds it now: {}\n",
                 claim.run_id, plan->label, e.what());
    } catch (const store::StoreError& e) {
      // The file itself refused a write (disk full, a table missing, read-only): no other run
      // can be stored either, so the sweep ends with this message and exit 1, and the run goes
      // back to pending rather than sitting under this process's dead lease.
      context.leases().forget(claim.run_id);
      context.progress().run_released(claim.run_id);
      throw store::StoreError(fmt::format("run {} ({}) stopped, the store refused a write: {}; {}",
                                          claim.run_id, plan->label, e.what(),
                                          end_lease(context.store(), claim.run_id, owner)));
    }
  }
}

}  // namespace

SweepSummary run_sweep(const sweep::Study& study, const SchedulerOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  StopSignal stop;
  SweepContext context(study, options);
  const int asked = options.threads > 0
                        ? options.threads
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // No more workers than runs left to claim: `--threads 4096` for 2 runs once started 4096.
  const std::int64_t open = context.before().pending + context.before().running;
  const int threads = static_cast<int>(std::clamp<std::int64_t>(open, 1, asked));
  {
    ProgressDisplay display(context.progress(), options.quiet, options.progress_interval);
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
    for (int k = 0; k < threads; ++k) {
      workers.emplace_back([&, k] {
        try {
          work(context, owner_id(fmt::format("w{}", k)));
        } catch (...) {
          // Stops the others (they checkpoint where they stand), so one broken file does not leave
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
