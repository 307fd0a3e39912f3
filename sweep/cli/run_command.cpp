// `sandpile run STUDY.toml --db RESULTS.sqlite`: the same command starts a sweep and resumes
// it. Before the store is opened, the study is validated exactly as `check` validates it
// (sweep::validate_study) and its cost is weighed: nothing is written for a study that cannot
// run, or that would run for more than a week of one core without --force. Exit statuses:
// exit_codes.hpp.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "sweep/cli/commands.hpp"
#include "sweep/cli/cost_guard.hpp"
#include "sweep/cli/exit_codes.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/cli/output_path.hpp"
#include "sweep/cli/subcommand.hpp"
#include "sweep/cli/summary_json.hpp"
#include "sweep/scheduler/progress.hpp"
#include "sweep/scheduler/scheduler.hpp"
#include "sweep/study/study.hpp"
#include "sweep/study/study_check.hpp"

namespace sandpile::cli {

namespace {

struct RunOptions {
  std::string study;
  std::string db;
  int threads = 0;
  bool retry_failed = false;
  std::string shard;
  bool mpi = false;
  std::optional<std::int64_t> checkpoint_every;  // unset: the study's
  bool quiet = false;
  bool force = false;
  int progress_every_s = 10;
  bool json = false;  // the summary as one JSON object on stdout
};

// The runs this command would start, their estimated time on one core (cost_guard.hpp, as
// `check` weighs them), and the refusal beyond the limit. Reads the store read-only. A study
// changed under its stored name is refused first, before any estimate is printed.
void weigh_cost(const sweep::Study& study, const sweep::StudyEstimate& estimate,
                const RunOptions& o, const store::Shard& shard) {
  const sweep::StoredStatus stored = sweep::read_stored_status(o.db, study);
  if (stored.change) throw std::runtime_error(*stored.change);
  const CostVerdict cost = weigh_runs(study, estimate, stored, o.db, o.retry_failed, shard);
  if (cost.runs == 0) return;
  if (!o.quiet) {
    fmt::print(stderr,
               "sandpile run: {} run(s) to run, estimated {} to {} of one core ({:.3g} "
               "disk-steps/s, {})\n",
               cost.runs, scheduler::duration_text(cost.wall.min_s),
               scheduler::duration_text(cost.wall.max_s), cost.rate.disk_steps_per_s,
               cost.rate.source);
  }
  if (cost.needs_force() && !o.force) {
    fmt::print(stderr,
               "sandpile run: {}: these runs need at least {} of one core ({:.3g} disk-steps), "
               "more than the {} a run starts without asking; `sandpile check {}` shows each "
               "run's time step and cost. Nothing was written. Run again with --force to start "
               "anyway\n",
               study.path, scheduler::duration_text(cost.wall.min_s), cost.disk_steps_min,
               scheduler::duration_text(force_threshold_core_s), study.path);
    throw CLI::RuntimeError(exit_code::not_confirmed);
  }
}

void run(const RunOptions& o) {
  scheduler::SchedulerOptions options;
  options.db = o.db;
  options.threads = o.threads;
  options.retry_failed = o.retry_failed;
  try {
    if (!o.shard.empty()) options.shard = scheduler::parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(e.what());  // a usage error (exit 2)
  }
  if (o.checkpoint_every) options.checkpoint_every = *o.checkpoint_every;
  options.quiet = o.quiet;
  options.progress_interval = std::chrono::seconds(o.progress_every_s);
#ifdef SANDPILE_VERSION
  options.code_version = SANDPILE_VERSION;
#endif
  sweep::InputLimits limits;
  limits.lifted = o.force;
  const sweep::Study study = sweep::load_study(o.study, limits);
  const sweep::StudyEstimate estimate = sweep::validate_study(study);
  for (const std::string& warning : estimate.warnings) {
    fmt::print(stderr, "sandpile run: warning: {}\n", warning);
  }
  // Under MPI every rank gets here and reads the store read-only, so all refuse alike.
  weigh_cost(study, estimate, o, options.shard);
  make_parent_folders(o.db);  // only once the study may run: a refused one leaves no trace
  const scheduler::SweepSummary summary =
      o.mpi ? scheduler::run_sweep_mpi(study, options) : scheduler::run_sweep(study, options);
  if (summary.mpi_worker) return;
  if (o.json) fmt::print("{}\n", sweep_summary_json(summary, study.name, o.db));
  if (!o.quiet) fmt::print(stderr, "sandpile run: {}\n", scheduler::summary_text(summary));
  if (summary.stop_signal != 0) {
    fmt::print(stderr, "sandpile run: stopped by signal {}; run the same command to resume\n",
               summary.stop_signal);
    throw CLI::RuntimeError(exit_code::signal_base + summary.stop_signal);
  }
  if (summary.after.failed > 0) {
    fmt::print(stderr,
               "sandpile run: {} run(s) failed; `sandpile status {}` lists the reasons, "
               "--retry-failed runs them again\n",
               summary.after.failed, o.db);
    throw CLI::RuntimeError(exit_code::runs_failed);
  }
  if (summary.after.done != summary.after.total()) {
    fmt::print(stderr,
               "sandpile run: {} of {} run(s) not done ({} running in another process, {} "
               "pending); run the same command again once they are free\n",
               summary.after.total() - summary.after.done, summary.after.total(),
               summary.after.running, summary.after.pending);
    throw CLI::RuntimeError(exit_code::runs_incomplete);
  }
}

}  // namespace

void register_run_command(CLI::App& app) {
  const auto [cmd, o] = add_subcommand_with<RunOptions>(
      app, "run",
      "Run (or resume) every run of a study not yet done, storing the results in a database. "
      "Exit status 0: every run in scope (the study, or its --shard) done; 1: bad study or "
      "store; 2: usage; 3: some runs failed; 4: some still pending or running elsewhere; 5: "
      "cost over a week of one core without --force; 128+N: stopped by signal N",
      [](const RunOptions& options) { run(options); });
  add_study_argument(*cmd, o->study);
  cmd->add_option("--db", o->db, "Result store (SQLite), created when missing (and its folder)")
      ->required();
  default_in_words(cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)"))
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--retry-failed", o->retry_failed, "Run failed runs again, from scratch");
  cmd->add_option("--shard", o->shard,
                  "Run only share i of N (i/N, 0 <= i < N), e.g. a cluster array task");
  cmd->add_flag("--mpi", o->mpi,
                "MPI task farm: under mpirun, rank 0 writes the database, the others run");
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "Drops between checkpoints of a run (0: only on SIGINT/SIGTERM); default: "
                  "the study's")
      ->check(integer_at_least(0));
  cmd->add_flag("--force", o->force,
                "Start even when the estimated cost is over a week of one core, or the study "
                "is above the input limits (1000 values an axis, 100000 runs)");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress or summary on stderr");
  cmd->add_option("--progress-every", o->progress_every_s,
                  "Seconds between progress lines when stderr is not a terminal")
      ->check(CLI::Range(1, 86400));
  cmd->add_flag("--json", o->json,
                "Also the summary as one JSON object on stdout (counts before and after)");
}

}  // namespace sandpile::cli
