// submissions.log in the submit folder: one line per `sandpile submit` with the job ids, so a
// later submit can refuse to run while the last one is still queued, and `status` can say
// which jobs to watch.
#pragma once

#include <string>
#include <vector>

#include "sweep/cli/slurm_layout.hpp"

namespace sandpile::cli {

struct Submission {
  std::string array, merge, mpi;  // job ids; empty when not submitted
  std::string shards;             // "0-3,5 of 8"
};

void append_submission(const SlurmLayout& layout, const Submission& submission);
// The job ids of the last line; empty when nothing was submitted yet.
std::vector<std::string> last_submission_jobs(const SlurmLayout& layout);

}  // namespace sandpile::cli
