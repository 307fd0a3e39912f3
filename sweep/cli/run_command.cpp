// `sandpile run STUDY.toml --db RESULTS.sqlite`: the same command starts a sweep and resumes
// it. Exit status: 0 when every run in scope is done, 3 when some failed (see `status`),
// 128 + signal when stopped by SIGINT/SIGTERM after checkpointing.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <string>

#include "sweep/cli/commands.hpp"
#include "sweep/cli/output_path.hpp"
#include "sweep/cli/summary_json.hpp"
#include "sweep/scheduler/scheduler.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::cli {

namespace {

struct RunOptions {
  std::string study;
  std::string db;
  int threads = 0;
  bool retry_failed = false;
  std::string shard;
  bool mpi = false;
  std::int64_t checkpoint_every = -1;  // -1: the study's
  bool quiet = false;
  int progress_every_s = 10;
  bool json = false;  // the summary as one JSON object on stdout
};

void run(const RunOptions& o) {
  const sweep::Study study = sweep::load_study(o.study);
  make_parent_folders(o.db);
  scheduler::SchedulerOptions options;
  options.db = o.db;
  options.threads = o.threads;
  options.retry_failed = o.retry_failed;
  if (!o.shard.empty()) options.shard = scheduler::parse_shard(o.shard);
  if (o.checkpoint_every >= 0) options.checkpoint_every = o.checkpoint_every;
  options.quiet = o.quiet;
  options.progress_interval = std::chrono::seconds(o.progress_every_s);
#ifdef SANDPILE_VERSION
  options.code_version = SANDPILE_VERSION;
#endif
  const scheduler::SweepSummary summary =
      o.mpi ? scheduler::run_sweep_mpi(study, options) : scheduler::run_sweep(study, options);
  if (summary.mpi_worker) return;
  if (o.json) fmt::print("{}\n", sweep_summary_json(summary, study.name, o.db));
  if (!o.quiet) fmt::print(stderr, "sandpile run: {}\n", scheduler::summary_text(summary));
  if (summary.stop_signal != 0) {
    fmt::print(stderr, "sandpile run: stopped by signal {}; run the same command to resume\n",
               summary.stop_signal);
    throw CLI::RuntimeError(128 + summary.stop_signal);
  }
  if (summary.after.failed > 0) {
    fmt::print(stderr,
               "sandpile run: {} run(s) failed; `sandpile status {}` lists the reasons, "
               "--retry-failed runs them again\n",
               summary.after.failed, o.db);
    throw CLI::RuntimeError(3);
  }
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run (or resume) every run of a study not yet done, storing the results in a database. "
      "Exit status 0: all done; 3: some runs failed; 128+N: stopped by signal N");
  cmd->add_option("study", o->study, "Study file (TOML)")->required();
  cmd->add_option("--db", o->db, "Result store (SQLite), created when missing (and its folder)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--retry-failed", o->retry_failed, "Run failed runs again, from scratch");
  cmd->add_option("--shard", o->shard,
                  "Run only share i of N (i/N, 0 <= i < N), e.g. a cluster array task");
  cmd->add_flag("--mpi", o->mpi,
                "MPI task farm: under mpirun, rank 0 writes the database, the others run");
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "Drops between checkpoints of a run (0: only on SIGINT/SIGTERM); default: "
                  "the study's")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet,-q", o->quiet, "No progress or summary on stderr");
  cmd->add_option("--progress-every", o->progress_every_s,
                  "Seconds between progress lines when stderr is not a terminal")
      ->check(CLI::Range(1, 86400));
  cmd->add_flag("--json", o->json,
                "Also the summary as one JSON object on stdout (counts before and after)");
  cmd->callback([o] { run(*o); });
}

}  // namespace sandpile::cli
