// Where `sandpile submit` keeps its files: a folder beside the result store (results.sqlite
// gets results.slurm/) holding the job scripts, one store per shard, the job logs and the list
// of submissions, so that a user can read the scripts, resubmit them by hand, and `status`
// can find the shards while they run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sandpile::cli {

class SlurmLayout {
 public:
  explicit SlurmLayout(const std::filesystem::path& db);

  const std::filesystem::path& db() const { return db_; }
  const std::filesystem::path& folder() const { return folder_; }
  std::filesystem::path array_script() const { return folder_ / "array.sbatch"; }
  std::filesystem::path merge_script() const { return folder_ / "merge.sbatch"; }
  std::filesystem::path mpi_script() const { return folder_ / "mpi.sbatch"; }
  std::filesystem::path logs() const { return folder_ / "logs"; }
  std::filesystem::path submissions() const { return folder_ / "submissions.log"; }
  // shard-0003-of-0016.sqlite: the count is in the name, so a later submission cannot mix
  // shards of another split of the study.
  std::filesystem::path shard_store(std::int64_t index, std::int64_t count) const;
  static std::string shard_store_pattern(std::int64_t count);  // the glob the merge job uses

  // The shard count of the stores already in the folder; nullopt when there are none. Throws
  // std::runtime_error when stores of two different counts are there.
  std::optional<std::int64_t> existing_shard_count() const;
  // The shard stores present, in index order.
  std::vector<std::filesystem::path> existing_shard_stores(std::int64_t count) const;

 private:
  std::filesystem::path db_, folder_;
};

}  // namespace sandpile::cli
