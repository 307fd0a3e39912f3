// A real single-node Slurm cluster for one test: slurm_test_cluster.sh starts munged,
// slurmctld and slurmd in a temporary folder and points SLURM_CONF at it; the destructor
// stops them, so no daemon outlives the test. Slurm's ports are fixed, so the tests that use
// one hold the ctest resource lock `slurm_cluster`.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sandpile::slurm::test {

// What is missing to start a cluster ("slurmctld, munged"), or nullopt when nothing is.
std::optional<std::string> missing_slurm_programs();

struct JobRecord {
  std::string id;     // "12" or "12_3" for task 3 of array job 12
  std::string state;  // COMPLETED, FAILED, TIMEOUT, ...
  int exit_code = -1;
};

class SlurmCluster {
 public:
  explicit SlurmCluster(const std::filesystem::path& folder);
  ~SlurmCluster();
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;

  // Polls squeue until none of the jobs is pending or running; false on timeout.
  bool wait_for_jobs(const std::vector<std::string>& ids, std::chrono::seconds timeout) const;
  // Every job and array task of these ids, from `scontrol show job` (MinJobAge keeps them).
  std::vector<JobRecord> records(const std::vector<std::string>& ids) const;
  // The controller and node logs, for a failure message.
  std::string logs() const;

 private:
  std::filesystem::path folder_;
};

// The job ids `sandpile submit` printed ("submitted array job 12 ... merge job 13").
std::vector<std::string> submitted_job_ids(const std::string& submit_output);

}  // namespace sandpile::slurm::test
