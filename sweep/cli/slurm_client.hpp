// The few Slurm client calls `sandpile submit` makes: sbatch --parsable, and squeue to see
// whether an earlier submission still has jobs in the queue.
#pragma once

#include <string>
#include <vector>

namespace sandpile::cli {

// Runs `sbatch --parsable ARGS...` and returns the job id. Throws std::runtime_error with
// sbatch's own message when it fails or prints no id.
std::string sbatch(const std::vector<std::string>& args);

// The ids, among those given, of jobs (or array tasks) still pending or running. A job the
// controller no longer knows counts as gone.
std::vector<std::string> jobs_in_queue(const std::vector<std::string>& job_ids);

}  // namespace sandpile::cli
