#include "sweep/cli/summary_json.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sweep/store/json_string.hpp"

namespace sandpile::cli {

namespace {

std::string counts_json(const store::StatusCounts& c) {
  return fmt::format(R"({{"done": {}, "failed": {}, "pending": {}, "running": {}, "total": {}}})",
                     c.done, c.failed, c.pending, c.running, c.total());
}

std::string number(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : "null";
}

}  // namespace

std::string sweep_summary_json(const scheduler::SweepSummary& s, const std::string& study,
                               const std::string& db) {
  return fmt::format(
      R"({{"study": {}, "db": {}, "finished": {}, "failed": {}, "interrupted": {}, )"
      R"("workers": {}, "wall_s": {}, "engine_s": {}, "stop_signal": {}, "before": {}, )"
      R"("after": {}, "all_done": {}}})",
      store::json_string(study), store::json_string(db), s.finished, s.failed, s.interrupted,
      s.workers, number(s.wall_s), number(s.engine_s), s.stop_signal, counts_json(s.before),
      counts_json(s.after), s.after.done == s.after.total() ? "true" : "false");
}

std::string merge_stats_json(const store::MergeStats& m, const std::string& output) {
  return fmt::format(
      R"({{"output": {}, "shards": {}, "runs_added": {}, "runs_finished": {}, "runs_failed": {}}})",
      store::json_string(output), m.shards, m.runs_added, m.runs_finished, m.runs_failed);
}

}  // namespace sandpile::cli
