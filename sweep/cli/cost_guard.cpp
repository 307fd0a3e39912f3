#include "sweep/cli/cost_guard.hpp"

namespace sandpile::cli {

CostVerdict weigh_runs(const sweep::Study& study, const sweep::StudyEstimate& estimate,
                       const sweep::StoredStatus& stored, const std::filesystem::path& database,
                       bool retry_failed, const store::Shard& shard) {
  CostVerdict verdict;
  for (std::size_t k = 0; k < study.runs.size(); ++k) {
    if (static_cast<std::int64_t>(k) % shard.count != shard.index) continue;
    const auto it = stored.status_by_id.find(study.runs[k].id);
    const std::string status = it == stored.status_by_id.end() ? "new" : it->second;
    if (status == "done" || (status == "failed" && !retry_failed)) continue;
    verdict.disk_steps_min += estimate.costs[k].disk_steps_min;
    verdict.disk_steps_max += estimate.costs[k].disk_steps_max;
    ++verdict.runs;
  }
  if (verdict.runs == 0) return verdict;
  verdict.rate = cost_rate(database);
  verdict.wall = wall_time(verdict.disk_steps_min, verdict.disk_steps_max, verdict.rate);
  return verdict;
}

}  // namespace sandpile::cli
