// The job scripts are bash: Slurm's --signal=B:... reaches only the batch shell, and a shell
// that waits on a background child runs its trap at once (it defers it until a foreground
// child exits), so the scripts run sandpile in the background and pass the signal on.
#include "sweep/cli/slurm_scripts.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "sweep/cli/exit_codes.hpp"

namespace sandpile::cli {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

namespace {

// #SBATCH lines are split at blanks and do not unquote, so paths on them must be plain.
std::string sbatch_path(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.find_first_of(" \t\n'\"\\$`") != std::string::npos) {
    throw std::invalid_argument(
        fmt::format("'{}': #SBATCH lines cannot carry blanks, quotes, '$' or '\\'; keep the "
                    "result store under a plain path",
                    text));
  }
  return text;
}

std::string job_name(const SubmitJob& job, std::string_view suffix) {
  std::string name = "sandpile-";
  for (const char c : job.study_name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    name += plain ? c : '_';
  }
  return name + std::string(suffix);
}

std::string resource_lines(const SlurmResources& r, bool with_cpus_and_mem) {
  std::string lines;
  if (with_cpus_and_mem) lines += fmt::format("#SBATCH --cpus-per-task={}\n", r.cpus_per_task);
  if (!r.time.empty()) lines += fmt::format("#SBATCH --time={}\n", r.time);
  if (!r.partition.empty()) lines += fmt::format("#SBATCH --partition={}\n", r.partition);
  if (!r.account.empty()) lines += fmt::format("#SBATCH --account={}\n", r.account);
  if (with_cpus_and_mem && !r.mem.empty()) lines += fmt::format("#SBATCH --mem={}\n", r.mem);
  for (const std::string& arg : r.sbatch_args) lines += fmt::format("#SBATCH {}\n", arg);
  return lines;
}

// Runs the command in the background, passes SIGINT on, and leaves its exit status in
// $status. At the time limit itself Slurm sends SIGTERM to every process of the job, sandpile
// included, so the shell only has to outlive it.
constexpr std::string_view run_in_background = R"(&
child=$!
trap 'kill -INT "$child" 2>/dev/null' INT
trap ':' TERM
while :; do
  wait "$child"
  status=$?
  kill -0 "$child" 2>/dev/null || break
done
)";

std::string exit_status_names() {
  return fmt::format(
      "# Exit statuses of `sandpile run` (sweep/cli/exit_codes.hpp).\n"
      "readonly all_done={} runs_failed={} runs_incomplete={} stopped_int={} stopped_term={}\n",
      exit_code::ok, exit_code::runs_failed, exit_code::runs_incomplete,
      exit_code::interrupted_by_sigint, exit_code::interrupted_by_sigterm);
}

}  // namespace

std::string array_script(const SlurmLayout& layout, const SubmitJob& job) {
  const std::string resubmit = fmt::format("{} submit {} --db {}", job.sandpile.string(),
                                           job.study.string(), layout.db().string());
  std::string text = fmt::format(
      "#!/bin/bash\n"
      "# Written by `sandpile submit`: array task i runs shard i of {} of study '{}'\n"
      "# ({}) into its own store in {}.\n"
      "# `{}` resubmits the shards with unfinished runs, which resume from their checkpoints;\n"
      "# by hand: sbatch --array=3,5 {}\n"
      "#SBATCH --job-name={}\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --signal=B:INT@{}\n"
      "#SBATCH --output={}/shard-%a-job-%A.out\n"
      "{}{}",
      job.shards, job.study_name, job.study.string(), layout.folder().string(), resubmit,
      layout.array_script().string(), job_name(job, ""), job.shards - 1, job.stop_before_s,
      sbatch_path(layout.logs()), resource_lines(job.resources, true),
      job.requeue ? "#SBATCH --requeue\n#SBATCH --open-mode=append\n" : "");
  text += fmt::format(
      "set -u\n"
      "readonly sandpile={} study={} folder={} shards={}\n"
      "{}"
      "readonly shard=${{SLURM_ARRAY_TASK_ID:?run this script with sbatch --array}}\n"
      "readonly db=$folder/$(printf 'shard-%04d-of-%04d.sqlite' \"$shard\" \"$shards\")\n"
      "\"$sandpile\" run \"$study\" --db \"$db\" --shard \"$shard/$shards\" "
      "--threads \"${{SLURM_CPUS_PER_TASK:-1}}\" --progress-every 60 ",
      shell_quote(job.sandpile.string()), shell_quote(job.study.string()),
      shell_quote(layout.folder().string()), job.shards, exit_status_names());
  text += run_in_background;
  text += fmt::format(
      "case $status in\n"
      "  \"$all_done\") echo \"sandpile submit: shard $shard: every run done\" ;;\n"
      "  \"$runs_failed\") echo \"sandpile submit: shard $shard: some runs failed; "
      "sandpile status $db lists them\" ;;\n"
      "  \"$runs_incomplete\") echo \"sandpile submit: shard $shard: some runs are held by "
      "another process; sandpile status $db shows which\" ;;\n"
      "  \"$stopped_int\" | \"$stopped_term\")\n"
      "    echo \"sandpile submit: shard $shard stopped before its time limit and "
      "checkpointed; {}\"\n"
      "{}"
      "    ;;\n"
      "  *) echo \"sandpile submit: shard $shard: sandpile run exited with status $status\" ;;\n"
      "esac\n"
      "exit \"$status\"\n",
      job.requeue ? "it requeues itself" : resubmit + " resubmits it",
      job.requeue ? "    scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\" && "
                    "exit 0\n"
                  : "");
  return text;
}

std::string merge_script(const SlurmLayout& layout, const SubmitJob& job) {
  SlurmResources resources = job.resources;
  resources.cpus_per_task = 1;
  return fmt::format(
      "#!/bin/bash\n"
      "# Written by `sandpile submit`: merges the shard stores of study '{}' into\n"
      "# {} once the array job has ended, whatever its tasks' exit statuses.\n"
      "#SBATCH --job-name={}\n"
      "#SBATCH --output={}/merge-job-%j.out\n"
      "{}"
      "set -u\n"
      "shopt -s nullglob\n"
      "readonly sandpile={} db={} folder={}\n"
      "shards=(\"$folder\"/{})\n"
      "if [ ${{#shards[@]}} -eq 0 ]; then\n"
      "  echo \"sandpile submit: no shard store in $folder: no array task got to start\"\n"
      "  exit 1\n"
      "fi\n"
      "\"$sandpile\" merge \"$db\" \"${{shards[@]}}\" || exit\n"
      "\"$sandpile\" status \"$db\"\n",
      job.study_name, layout.db().string(), job_name(job, "-merge"), sbatch_path(layout.logs()),
      resource_lines(resources, false), shell_quote(job.sandpile.string()),
      shell_quote(layout.db().string()), shell_quote(layout.folder().string()),
      SlurmLayout::shard_store_pattern(job.shards));
}

std::string mpi_script(const SlurmLayout& layout, const SubmitJob& job) {
  SlurmResources resources = job.resources;
  resources.cpus_per_task = 1;  // one run per rank
  // Without B: Slurm signals every rank; each checkpoints its run inside the drop
  // through rank 0, which owns the store.
  std::string text = fmt::format(
      "#!/bin/bash\n"
      "# Written by `sandpile submit --mpi`: the MPI farm of study '{}' ({}) under srun;\n"
      "# rank 0 owns {} and hands runs to the other {} ranks.\n"
      "# `{} submit {} --db {} --mpi` submits it again; runs resume from their checkpoints.\n"
      "#SBATCH --job-name={}\n"
      "#SBATCH --ntasks={}\n"
      "#SBATCH --signal=INT@{}\n"
      "#SBATCH --output={}/mpi-job-%j.out\n"
      "{}"
      "set -u\n"
      "readonly sandpile={} study={} db={}\n"
      "{}"
      "srun --mpi=pmix \"$sandpile\" run \"$study\" --db \"$db\" --mpi --progress-every 60 ",
      job.study_name, job.study.string(), layout.db().string(), job.mpi_tasks - 1,
      job.sandpile.string(), job.study.string(), layout.db().string(), job_name(job, "-mpi"),
      job.mpi_tasks, job.stop_before_s, sbatch_path(layout.logs()), resource_lines(resources, true),
      shell_quote(job.sandpile.string()), shell_quote(job.study.string()),
      shell_quote(layout.db().string()), exit_status_names());
  text += run_in_background;
  text += "exit \"$status\"\n";
  return text;
}

}  // namespace sandpile::cli
