// How far the shards of a submitted study are: read from the shard stores in the submit
// folder (read-only, also while the array tasks write them), for `status` and for `submit`
// to know which shards still have runs to do.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "sweep/cli/slurm_layout.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::cli {

struct ShardProgress {
  std::int64_t index = 0;
  store::StatusCounts runs;  // the runs of the shard (every study in its store)
  std::int64_t drops_done = 0, drops_planned = 0;           // checkpointed drops count as done
  std::vector<std::pair<std::string, std::string>> failed;  // run id, reason
};

// The shards whose stores exist, in index order.
std::vector<ShardProgress> read_shard_progress(const SlurmLayout& layout, std::int64_t count);

// Ids of the runs that are done or failed in a store; empty when the file does not exist.
std::set<std::string> finished_run_ids(const std::filesystem::path& db);

// The table `status` prints, with the failed runs of the shards and the last submission;
// nothing when the store has no submit folder.
void print_shard_status(const std::filesystem::path& db, std::ostream& out);

}  // namespace sandpile::cli
