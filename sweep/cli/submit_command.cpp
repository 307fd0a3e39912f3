// `sandpile submit STUDY.toml --db RESULTS.sqlite`: runs a study on a Slurm cluster as a job
// array of shards and a merge job after it, and, run again, resubmits only the shards whose
// runs are not all done or failed (they resume from their checkpoints).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/cli/commands.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/cli/shard_progress.hpp"
#include "sweep/cli/slurm_client.hpp"
#include "sweep/cli/slurm_scripts.hpp"
#include "sweep/cli/subcommand.hpp"
#include "sweep/cli/submission_log.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::cli {

namespace {

// Slurm's default MaxArraySize is 1001.
constexpr std::int64_t max_default_shards = 1000;

// sbatch --time's forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S. Checked here, since a typo
// would otherwise surface only in the sbatch call (or be taken by a Slurm that reads it oddly).
// Without <regex>: GCC 12's std::regex trips -Werror=maybe-uninitialized in the sanitizer build.
bool is_slurm_time(std::string_view text) {
  auto digits = [](std::string_view part, std::size_t most) {
    return !part.empty() && part.size() <= most &&
           std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  // Up to three fields split by ':', the first of `first_most` digits, the others of 1–2.
  auto fields = [&](std::string_view clock, std::size_t first_most) {
    for (int k = 0; k < 3; ++k) {
      const auto colon = clock.find(':');
      if (!digits(clock.substr(0, colon), k == 0 ? first_most : 2)) return false;
      if (colon == std::string_view::npos) return true;
      clock.remove_prefix(colon + 1);
    }
    return false;
  };
  constexpr std::size_t any = std::string_view::npos;
  const auto dash = text.find('-');
  if (dash == std::string_view::npos) return fields(text, any);
  return digits(text.substr(0, dash), any) && fields(text.substr(dash + 1), 2);
}

CLI::Validator slurm_time() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (is_slurm_time(text)) return {};
        return fmt::format("a Slurm time limit (M, M:S, H:M:S, D-H, D-H:M or D-H:M:S), got {}",
                           text);
      },
      "TIME");
}

struct SubmitOptions {
  std::string study, db;
  std::int64_t shards = 0;  // 0: from the run count
  SlurmResources resources;
  int stop_before_s = 300;
  bool requeue = false, mpi = false, dry_run = false;
  int ntasks = 0;  // --mpi ranks; 0: from the run count
};

std::int64_t shard_count(const SubmitOptions& o, const SlurmLayout& layout, std::int64_t runs) {
  const auto existing = layout.existing_shard_count();
  if (existing) {
    if (o.shards != 0 && o.shards != *existing) {
      throw std::runtime_error(fmt::format(
          "--shards {}: {} already holds the stores of a split into {} shards; resubmitting "
          "keeps that split (leave --shards out), or move those stores away to split anew",
          o.shards, layout.folder().string(), *existing));
    }
    return *existing;
  }
  if (o.shards > runs) {
    throw std::runtime_error(
        fmt::format("--shards {}: study '{}' has only {} run(s)", o.shards, o.study, runs));
  }
  if (o.shards != 0) return o.shards;
  // One run per worker thread of a task: short tasks, and a task's threads all busy.
  const std::int64_t per_task = o.resources.cpus_per_task;
  return std::clamp<std::int64_t>((runs + per_task - 1) / per_task, 1, max_default_shards);
}

// The shards with a run that neither the merged store nor the shard's own has finished.
std::vector<std::int64_t> open_shards(const sweep::Study& study, const SlurmLayout& layout,
                                      std::int64_t count) {
  const std::set<std::string> merged = finished_run_ids(layout.db());
  std::vector<std::int64_t> open;
  for (std::int64_t i = 0; i < count; ++i) {
    const std::set<std::string> own = finished_run_ids(layout.shard_store(i, count));
    for (std::size_t k = static_cast<std::size_t>(i); k < study.runs.size();
         k += static_cast<std::size_t>(count)) {
      const std::string& id = study.runs[k].id;
      if (!merged.contains(id) && !own.contains(id)) {
        open.push_back(i);
        break;
      }
    }
  }
  return open;
}

// True when a shard store holds a finished run the merged store lacks.
bool merge_pending(const SlurmLayout& layout, std::int64_t count) {
  const std::set<std::string> merged = finished_run_ids(layout.db());
  for (const std::filesystem::path& shard : layout.existing_shard_stores(count)) {
    for (const std::string& id : finished_run_ids(shard)) {
      if (!merged.contains(id)) return true;
    }
  }
  return false;
}

// "0-3,5,7-9" for sbatch --array.
std::string index_ranges(const std::vector<std::int64_t>& indices) {
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t end = k;
    while (end + 1 < indices.size() && indices[end + 1] == indices[end] + 1) ++end;
    parts.push_back(end == k ? fmt::format("{}", indices[k])
                             : fmt::format("{}-{}", indices[k], indices[end]));
    k = end + 1;
  }
  return fmt::format("{}", fmt::join(parts, ","));
}

void write_script(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
  std::filesystem::permissions(path, std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add);
}

void refuse_while_queued(const SlurmLayout& layout) {
  const std::vector<std::string> ids = last_submission_jobs(layout);
  const std::vector<std::string> queued = jobs_in_queue(ids);
  if (!queued.empty()) {
    throw std::runtime_error(fmt::format(
        "job(s) {} of the last submission of {} are still in the queue (`squeue -j {}`); "
        "wait for them to end or scancel them before submitting again",
        fmt::join(queued, ", "), layout.db().string(), fmt::join(queued, ",")));
  }
}

SubmitJob job_for(const SubmitOptions& o, const sweep::Study& study, std::int64_t shards) {
  SubmitJob job;
  job.sandpile = std::filesystem::canonical("/proc/self/exe");
  job.study = std::filesystem::absolute(o.study);
  job.study_name = study.name;
  job.shards = shards;
  job.stop_before_s = o.stop_before_s;
  job.requeue = o.requeue;
  job.resources = o.resources;
  const auto runs = static_cast<int>(study.runs.size());
  job.mpi_tasks = o.ntasks != 0 ? o.ntasks : std::clamp(runs + 1, 2, 65);
  return job;
}

// The merged store exists from the start, with the study's runs pending, so that `status`
// works while the shards run.
void register_in_store(const sweep::Study& study, const SlurmLayout& layout) {
  std::vector<store::RunSpec> specs;
  for (const sweep::RunPlan& plan : study.runs) specs.push_back(plan.spec());
  store::ResultStore(layout.db()).register_study(study.name, study.text, specs);
}

void print_dry_run(const std::filesystem::path& script, const std::string& text,
                   const std::string& command) {
  fmt::print("# {}\n{}\n# would be submitted with: {}\n\n", script.string(), text, command);
}

void submit_mpi(const SubmitOptions& o, const sweep::Study& study, const SlurmLayout& layout) {
  const SubmitJob job = job_for(o, study, 1);
  const std::string text = mpi_script(layout, job);
  const std::set<std::string> finished = finished_run_ids(layout.db());
  if (std::all_of(study.runs.begin(), study.runs.end(),
                  [&](const sweep::RunPlan& run) { return finished.contains(run.id); })) {
    fmt::print("every run of study '{}' is done or failed in {}; nothing to submit\n", study.name,
               layout.db().string());
    return;
  }
  if (o.dry_run) {
    print_dry_run(layout.mpi_script(), text, "sbatch --parsable " + layout.mpi_script().string());
    return;
  }
  refuse_while_queued(layout);
  std::filesystem::create_directories(layout.logs());
  register_in_store(study, layout);
  write_script(layout.mpi_script(), text);
  const std::string id = sbatch({layout.mpi_script().string()});
  Submission submission;
  submission.mpi = id;
  append_submission(layout, submission);
  fmt::print(
      "submitted MPI job {} ({} ranks) of study '{}' into {}\nwatch it: squeue -j {}; "
      "sandpile status {}\n",
      id, job.mpi_tasks, study.name, layout.db().string(), id, layout.db().string());
}

void submit(const SubmitOptions& o) {
  const sweep::Study study = sweep::load_study(o.study);
  const SlurmLayout layout(o.db);
  if (o.mpi) {
    submit_mpi(o, study, layout);
    return;
  }
  const std::int64_t count = shard_count(o, layout, static_cast<std::int64_t>(study.runs.size()));
  const std::vector<std::int64_t> open = open_shards(study, layout, count);
  const SubmitJob job = job_for(o, study, count);
  const std::string array_text = array_script(layout, job);
  const std::string merge_text = merge_script(layout, job);
  const bool merge_only = open.empty();
  if (merge_only && !merge_pending(layout, count)) {
    fmt::print("every run of study '{}' is done or failed in {}; nothing to submit\n", study.name,
               layout.db().string());
    return;
  }
  const std::string array_list = index_ranges(open);
  if (o.dry_run) {
    if (!merge_only) {
      print_dry_run(layout.array_script(), array_text,
                    fmt::format("sbatch --parsable --array={} {}", array_list,
                                layout.array_script().string()));
    }
    print_dry_run(layout.merge_script(), merge_text,
                  fmt::format("sbatch --parsable {}{}",
                              merge_only ? ""
                                         : "--dependency=afterany:"
                                           "<array job id> ",
                              layout.merge_script().string()));
    return;
  }
  refuse_while_queued(layout);
  std::filesystem::create_directories(layout.logs());
  register_in_store(study, layout);
  write_script(layout.array_script(), array_text);
  write_script(layout.merge_script(), merge_text);
  Submission submission;
  if (!merge_only) {
    submission.array = sbatch({"--array=" + array_list, layout.array_script().string()});
    submission.shards = fmt::format("{} of {}", array_list, count);
  }
  std::vector<std::string> merge_args;
  if (!merge_only) merge_args.push_back("--dependency=afterany:" + submission.array);
  merge_args.push_back(layout.merge_script().string());
  submission.merge = sbatch(merge_args);
  append_submission(layout, submission);
  if (merge_only) {
    fmt::print(
        "every run of study '{}' is done or failed in its shards; submitted merge job {} "
        "into {}\n",
        study.name, submission.merge, layout.db().string());
  } else {
    fmt::print(
        "submitted array job {} (shards {} of {} of study '{}') and merge job {} after "
        "it into {}\n",
        submission.array, array_list, count, study.name, submission.merge, layout.db().string());
  }
  const std::string ids = merge_only ? submission.merge : submission.array + "," + submission.merge;
  fmt::print("watch them: squeue -j {}; sandpile status {}\n{}\n", ids, layout.db().string(),
             o.requeue ? "shards stopped by their time limit checkpoint and requeue themselves"
                       : "shards stopped by their time limit checkpoint; this command run again "
                         "resubmits them");
}

}  // namespace

void register_submit_command(CLI::App& app) {
  const auto [cmd, o] = add_subcommand_with<SubmitOptions>(
      app, "submit",
      "Run a study on a Slurm cluster: a job array of shards, each into its own store beside "
      "the result store, and a merge job after it. Run again, it resubmits the shards with "
      "unfinished runs, which resume from their checkpoints",
      [](const SubmitOptions& options) { submit(options); });
  add_study_argument(*cmd, o->study)->check(CLI::ExistingFile);
  cmd->add_option("--db", o->db, "Result store the merge job writes (SQLite)")->required();
  default_in_words(cmd->add_option("--shards", o->shards,
                                   "Array tasks, each one shard of the study (default: runs / "
                                   "--cpus-per-task, at most 1000)"))
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}));
  cmd->add_option("--time", o->resources.time,
                  "Time limit of each task (sbatch --time: minutes, h:mm:ss, d-hh:mm)")
      ->check(slurm_time());
  cmd->add_option("--cpus-per-task", o->resources.cpus_per_task,
                  "Cores per task; its worker threads")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--partition", o->resources.partition, "Slurm partition");
  cmd->add_option("--account", o->resources.account, "Slurm account");
  cmd->add_option("--mem", o->resources.mem, "Memory per task (sbatch --mem, e.g. 2G)");
  cmd->add_option("--sbatch-arg", o->resources.sbatch_args,
                  "A further sbatch option for every job, e.g. --sbatch-arg=--qos=long");
  cmd->add_option("--stop-before", o->stop_before_s,
                  "Seconds before the time limit at which a task checkpoints and stops")
      ->check(CLI::Range(10, 86400));
  cmd->add_flag("--requeue", o->requeue,
                "A task stopped by its time limit puts itself back in the queue, so the study "
                "finishes without running submit again");
  cmd->add_flag("--mpi", o->mpi,
                "One job: the MPI farm under srun writing the store itself, instead of an array");
  default_in_words(
      cmd->add_option("--ntasks", o->ntasks, "With --mpi: ranks (default: runs + 1, at most 65)"))
      ->check(CLI::Range(2, 100000));
  cmd->add_flag("--dry-run", o->dry_run, "Print the scripts and sbatch commands; submit nothing");
}

}  // namespace sandpile::cli
