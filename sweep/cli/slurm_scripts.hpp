// The batch scripts of `sandpile submit`, as text: an array job whose task i runs shard i of
// the study into its own store, a merge job, and the MPI farm under srun. They are written
// beside the store for the user to read and resubmit; nothing here talks to Slurm.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/cli/slurm_layout.hpp"

namespace sandpile::cli {

// What every job asks of Slurm; empty fields are left to the partition's defaults.
struct SlurmResources {
  std::string time;  // --time, in Slurm's formats (minutes, h:mm:ss, d-hh)
  int cpus_per_task = 1;
  std::string partition, account, mem;
  std::vector<std::string> sbatch_args;  // further #SBATCH options, e.g. "--qos=long"
};

struct SubmitJob {
  std::filesystem::path sandpile;  // the executable the tasks run (absolute)
  std::filesystem::path study;     // the study file (absolute)
  std::string study_name;
  std::int64_t shards = 1;
  // Seconds before the time limit at which Slurm signals the batch shell, which asks sandpile
  // to checkpoint each run inside its drop and stop (Slurm may signal up to a minute earlier).
  int stop_before_s = 300;
  bool requeue = false;  // a task stopped by its time limit puts itself back in the queue
  int mpi_tasks = 0;     // submit --mpi: ranks of the farm (rank 0 owns the store)
  SlurmResources resources;
};

// Throws std::invalid_argument when a path holds characters #SBATCH lines cannot carry.
std::string array_script(const SlurmLayout& layout, const SubmitJob& job);
std::string merge_script(const SlurmLayout& layout, const SubmitJob& job);
std::string mpi_script(const SlurmLayout& layout, const SubmitJob& job);

// 'text' for a POSIX shell.
std::string shell_quote(const std::string& text);

}  // namespace sandpile::cli
