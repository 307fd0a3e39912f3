// `sandpile run --mpi`: rank 0 owns the store (the one writer) and hands runs to the other
// ranks as they free up; a worker executes a run exactly as a local thread would and sends
// its checkpoints, snapshots and outcome back as serialised bytes for rank 0 to write.
#include "sweep/scheduler/scheduler.hpp"

#ifdef SANDPILE_MPI

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>
#include <vector>

#include "sweep/scheduler/mpi_messages.hpp"
#include "sweep/scheduler/owner_id.hpp"
#include "sweep/scheduler/stop_signal.hpp"
#include "sweep/scheduler/sweep_context.hpp"

namespace sandpile::scheduler {

namespace {

void send(int rank, MpiTag tag, const std::vector<std::byte>& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, static_cast<int>(tag),
           MPI_COMM_WORLD);
}

struct Message {
  int source = 0;
  MpiTag tag = MpiTag::stop;
  std::vector<std::byte> bytes;
};

Message receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  Message m{probed.MPI_SOURCE, static_cast<MpiTag>(probed.MPI_TAG),
            std::vector<std::byte>(static_cast<std::size_t>(count))};
  MPI_Recv(m.bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return m;
}

// --- worker ranks -------------------------------------------------------------------------

class MpiSink final : public RunSink {
 public:
  explicit MpiSink(std::string run_id) : run_id_(std::move(run_id)) {}
  void save_checkpoint(std::int64_t drop, std::span<const std::byte> blob) override {
    send(0, MpiTag::checkpoint,
         encode_checkpoint_message({run_id_, drop, {blob.begin(), blob.end()}}));
  }
  void save_snapshot(const PileSnapshot& snapshot) override {
    send(0, MpiTag::snapshot, encode_snapshot_message({run_id_, snapshot}));
  }
  void drops_done(std::int64_t new_drops, std::int64_t resumed) override {
    send(0, MpiTag::progress, encode_progress_message({new_drops, resumed}));
  }

 private:
  std::string run_id_;
};

bool stop_message_waiting() {
  int flag = 0;
  MPI_Iprobe(0, static_cast<int>(MpiTag::stop), MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
  return flag != 0;
}

void serve(const sweep::Study& study, const SchedulerOptions& options) {
  std::map<std::string, const sweep::RunPlan*, std::less<>> plans;
  for (const sweep::RunPlan& plan : study.runs) plans.emplace(plan.id, &plan);
  const ExecutorOptions executor{options.checkpoint_every.value_or(study.checkpoint_every),
                                 study.snapshot_drops};
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    const Message message = receive(status);
    if (message.tag == MpiTag::stop) return;
    const Assignment assignment = decode_assignment(message.bytes);
    OutcomeMessage report{assignment.run_id, {}};
    const auto plan = plans.find(assignment.run_id);
    if (plan == plans.end()) {
      report.outcome.kind = OutcomeKind::failed;
      report.outcome.reason =
          fmt::format("run {} is not in {} as this rank read it", assignment.run_id, study.path);
    } else {
      MpiSink sink(assignment.run_id);
      std::optional<std::span<const std::byte>> state;
      if (assignment.checkpoint) state = *assignment.checkpoint;
      report.outcome = execute_run(*plan->second, executor, state, sink, [] {
        return StopSignal::requested() || stop_message_waiting();
      });
    }
    send(0, MpiTag::outcome, encode_outcome_message(report));
  }
}

// --- rank 0 -------------------------------------------------------------------------------

struct WorkerRank {
  enum class State { idle, busy, stopped } state = State::idle;
  std::string owner;
  store::Claim claim;
  std::shared_ptr<const std::atomic<bool>> lost;
};

class Farm {
 public:
  Farm(SweepContext& context, int ranks) : context_(context), workers_(ranks) {
    for (int r = 1; r < ranks; ++r) workers_[r].owner = owner_id(fmt::format("rank{}", r));
  }

  void run() {
    while (true) {
      if (!stop_sent_ && StopSignal::requested()) {
        for (int r = 1; r < size(); ++r) stop(r);
        stop_sent_ = true;
      }
      if (!stop_sent_) assign_idle();
      if (none_busy()) break;
      handle_messages();
    }
  }

 private:
  int size() const { return static_cast<int>(workers_.size()); }

  bool none_busy() const {
    for (int r = 1; r < size(); ++r) {
      if (workers_[r].state == WorkerRank::State::busy) return false;
    }
    return true;
  }

  // A busy rank gets the stop too: it polls for it between drops, checkpoints, reports
  // `interrupted` and then reads the stop.
  void stop(int rank) {
    WorkerRank& w = workers_[rank];
    if (w.state == WorkerRank::State::stopped) return;
    send(rank, MpiTag::stop, {});
    if (w.state == WorkerRank::State::idle) w.state = WorkerRank::State::stopped;
    stopping_.push_back(rank);
  }

  bool stopping(int rank) const {
    return std::find(stopping_.begin(), stopping_.end(), rank) != stopping_.end();
  }

  void assign_idle() {
    for (int r = 1; r < size(); ++r) {
      WorkerRank& w = workers_[r];
      if (w.state != WorkerRank::State::idle) continue;
      auto claimed = context_.claim(w.owner);
      if (!claimed) {
        stop(r);
        continue;
      }
      w.claim = claimed->first;
      w.lost = context_.leases().keep(w.claim.run_id, w.owner);
      Assignment assignment{w.claim.run_id, std::nullopt};
      if (auto checkpoint = context_.store().load_checkpoint(w.claim.run_id)) {
        assignment.checkpoint = std::move(checkpoint->state);
      }
      send(r, MpiTag::assign, encode_assignment(assignment));
      w.state = WorkerRank::State::busy;
    }
  }

  // Waits for at least one message, polling so that a signal is noticed and rank 0 does not
  // spin a core the workers need.
  void handle_messages() {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        handle(receive(status));
        return;
      }
      if (StopSignal::requested() && !stop_sent_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  void handle(const Message& m) {
    WorkerRank& w = workers_[m.source];
    switch (m.tag) {
      case MpiTag::checkpoint: {
        const CheckpointMessage c = decode_checkpoint_message(m.bytes);
        context_.store().save_checkpoint(c.run_id, w.owner, c.drop, c.state);
        break;
      }
      case MpiTag::snapshot: {
        const SnapshotMessage s = decode_snapshot_message(m.bytes);
        context_.store().save_snapshot(s.run_id, s.snapshot);
        break;
      }
      case MpiTag::progress: {
        const ProgressMessage p = decode_progress_message(m.bytes);
        context_.progress().drops_done(w.claim.run_id, p.new_drops, p.resumed);
        break;
      }
      case MpiTag::outcome: {
        const OutcomeMessage o = decode_outcome_message(m.bytes);
        context_.leases().forget(w.claim.run_id);
        context_.record(w.claim, w.owner, o.outcome, w.lost->load());
        w.state = WorkerRank::State::idle;
        // A rank that stopped on its own signal would stop every run it is given.
        if (stopping(m.source)) {
          w.state = WorkerRank::State::stopped;
        } else if (o.outcome.kind == OutcomeKind::interrupted) {
          stop(m.source);
        }
        break;
      }
      default:
        throw std::runtime_error(fmt::format("rank 0: unexpected message {} from rank {}",
                                             static_cast<int>(m.tag), m.source));
    }
  }

  SweepContext& context_;
  std::vector<WorkerRank> workers_;
  std::vector<int> stopping_;
  bool stop_sent_ = false;
};

}  // namespace

SweepSummary run_sweep_mpi(const sweep::Study& study, const SchedulerOptions& options) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  SweepSummary summary;
  try {
    StopSignal stop;
    if (ranks < 2) {
      throw std::runtime_error(
          "--mpi needs at least 2 ranks (rank 0 only hands out runs), e.g. mpirun -np 3");
    }
    const auto started = std::chrono::steady_clock::now();
    if (rank == 0) {
      SweepContext context(study, options);
      {
        ProgressDisplay display(context.progress(), options.quiet, options.progress_interval);
        Farm(context, ranks).run();
      }
      context.tally(summary);
      summary.workers = ranks - 1;
    } else {
      serve(study, options);
      summary.mpi_worker = true;
    }
    summary.stop_signal = StopSignal::signal_number();
    summary.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  } catch (const std::exception& e) {
    // One rank's failure must not leave the others waiting for it forever.
    fmt::print(stderr, "sandpile run (rank {}): {}\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return summary;
}

}  // namespace sandpile::scheduler

#else

#include <stdexcept>

namespace sandpile::scheduler {

SweepSummary run_sweep_mpi(const sweep::Study&, const SchedulerOptions&) {
  throw std::runtime_error(
      "this sandpile was built without MPI (configure with -DSANDPILE_MPI=ON)");
}

}  // namespace sandpile::scheduler

#endif
