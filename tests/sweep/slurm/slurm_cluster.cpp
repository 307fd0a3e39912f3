// The cluster's start and stop live in a shell script (also usable by hand); this side runs it
// and reads squeue and scontrol.
#include "slurm_cluster.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace sandpile::slurm::test {

namespace {

const std::filesystem::path cluster_script =
    std::filesystem::path(SANDPILE_SOURCE_DIR) / "tests/sweep/slurm/slurm_test_cluster.sh";

struct Output {
  int status = -1;
  std::string text;
};

Output shell(const std::string& command) {
  Output out;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (const auto n = std::fread(buffer, 1, sizeof buffer, pipe)) out.text.append(buffer, n);
  out.status = ::pclose(pipe);
  return out;
}

bool executable_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(std::string(path ? path : "") + ":/usr/sbin:/sbin");
  for (std::string d; std::getline(dirs, d, ':');) {
    if (!d.empty() && ::access((std::filesystem::path(d) / program).c_str(), X_OK) == 0) {
      return true;
    }
  }
  return false;
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string joined(const std::vector<std::string>& ids) {
  std::string text;
  for (const std::string& id : ids) text += (text.empty() ? "" : ",") + id;
  return text;
}

// The value of " KEY=" in a `scontrol --oneliner` line, up to the next blank. (No std::regex:
// GCC 12 warns inside it under the sanitizer build.)
std::string field(const std::string& line, const std::string& key) {
  std::size_t at = line.rfind(key, 0) == 0 ? 0 : line.find(" " + key);
  if (at == std::string::npos) return {};
  if (line[at] == ' ') ++at;
  const std::size_t begin = at + key.size();
  return line.substr(begin, line.find(' ', begin) - begin);
}

}  // namespace

std::optional<std::string> missing_slurm_programs() {
  std::string missing;
  for (const char* program :
       {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "srun"}) {
    if (!executable_on_path(program))
      missing += (missing.empty() ? "" : ", ") + std::string(program);
  }
  if (missing.empty()) return std::nullopt;
  return missing;
}

SlurmCluster::SlurmCluster(const std::filesystem::path& folder) : folder_(folder) {
  const Output started =
      shell(fmt::format("bash '{}' start '{}'", cluster_script.string(), folder_.string()));
  const std::string conf = (folder_ / "slurm.conf").string();
  ::setenv("SLURM_CONF", conf.c_str(), 1);
  if (started.status != 0) {
    const std::string message = started.text + logs();
    shell(fmt::format("bash '{}' stop '{}'", cluster_script.string(), folder_.string()));
    throw std::runtime_error("cannot start the test cluster: " + message);
  }
}

SlurmCluster::~SlurmCluster() {
  shell(fmt::format("bash '{}' stop '{}'", cluster_script.string(), folder_.string()));
  ::unsetenv("SLURM_CONF");
}

bool SlurmCluster::wait_for_jobs(const std::vector<std::string>& ids,
                                 std::chrono::seconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const Output queued = shell("squeue --noheader --format %i --jobs " + joined(ids));
    if (queued.status == 0 && queued.text.find_first_not_of(" \n") == std::string::npos) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  return false;
}

std::vector<JobRecord> SlurmCluster::records(const std::vector<std::string>& ids) const {
  std::vector<JobRecord> records;
  for (const std::string& id : ids) {
    const Output shown = shell("scontrol --oneliner show job " + id);
    std::istringstream lines(shown.text);
    for (std::string line; std::getline(lines, line);) {
      JobRecord r;
      r.id = field(line, "JobId=");
      if (r.id.empty()) continue;
      const std::string array = field(line, "ArrayJobId="), task = field(line, "ArrayTaskId=");
      if (!array.empty() && !task.empty()) r.id = array + "_" + task;
      r.state = field(line, "JobState=");
      const std::string code = field(line, "ExitCode=");
      if (!code.empty()) r.exit_code = std::stoi(code.substr(0, code.find(':')));
      records.push_back(r);
    }
  }
  return records;
}

std::string SlurmCluster::logs() const {
  return fmt::format("\n--- slurmctld.log\n{}\n--- slurmd.log\n{}",
                     read_whole_file(folder_ / "slurmctld.log"),
                     read_whole_file(folder_ / "slurmd.log"));
}

std::vector<std::string> submitted_job_ids(const std::string& submit_output) {
  std::vector<std::string> ids;
  for (const std::string tag : {"array job ", "merge job ", "MPI job "}) {
    const std::size_t at = submit_output.find(tag);
    if (at == std::string::npos) continue;
    const std::size_t begin = at + tag.size();
    const std::size_t end = submit_output.find_first_not_of("0123456789", begin);
    if (end > begin) ids.push_back(submit_output.substr(begin, end - begin));
  }
  return ids;
}

}  // namespace sandpile::slurm::test
