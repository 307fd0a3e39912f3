#include "sweep/cli/summary_json.hpp"

#include "sweep/store/json_dump.hpp"

namespace sandpile::cli {

namespace {

using store::Json;

Json counts_json(const store::StatusCounts& c) {
  return {{"done", c.done},
          {"failed", c.failed},
          {"pending", c.pending},
          {"running", c.running},
          {"total", c.total()}};
}

}  // namespace

std::string sweep_summary_json(const scheduler::SweepSummary& s, const std::string& study,
                               const std::string& db) {
  const Json summary = {{"study", study},
                        {"db", db},
                        {"finished", s.finished},
                        {"failed", s.failed},
                        {"interrupted", s.interrupted},
                        {"workers", s.workers},
                        {"wall_s", s.wall_s},
                        {"engine_s", s.engine_s},
                        {"stop_signal", s.stop_signal},
                        {"before", counts_json(s.before)},
                        {"after", counts_json(s.after)},
                        {"all_done", s.after.done == s.after.total()}};
  return store::dump_json(summary);
}

std::string merge_stats_json(const store::MergeStats& m, const std::string& output) {
  const Json stats = {{"output", output},
                      {"shards", m.shards},
                      {"runs_added", m.runs_added},
                      {"runs_finished", m.runs_finished},
                      {"runs_failed", m.runs_failed}};
  return store::dump_json(stats);
}

}  // namespace sandpile::cli
