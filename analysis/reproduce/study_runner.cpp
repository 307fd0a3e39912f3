// Loading, running and costing the reproduction's studies.
#include "analysis/reproduce/study_runner.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "sweep/scheduler/scheduler.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::reproduce {

std::vector<LoadedStudy> load_figure_studies(const std::vector<FigureId>& figures, Variant variant,
                                             const std::filesystem::path& studies_dir) {
  std::vector<LoadedStudy> out;
  for (FigureId id : figures)
    for (std::string_view file : figure(id).study_files) {
      const auto path = study_path(studies_dir, variant, file);
      out.push_back({id, path, sweep::load_study(path.string())});
    }
  return out;
}

SweepOutcome run_figure_studies(const std::vector<LoadedStudy>& studies,
                                const SweepOptions& options) {
  SweepOutcome outcome;
  // The studies with the most runs first: a study that shares all its runs with a larger one
  // (Fig. 2 with Fig. 3, Fig. 5/6 and 8 with Fig. 7) then finds them done, instead of running
  // its single run while the other workers wait.
  std::vector<const LoadedStudy*> order;
  for (const auto& s : studies) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(), [](const LoadedStudy* a, const LoadedStudy* b) {
    return a->study.runs.size() > b->study.runs.size();
  });
  for (const LoadedStudy* study : order) {
    const LoadedStudy& s = *study;
    scheduler::SchedulerOptions o;
    o.db = options.database;
    o.threads = options.threads;
    o.quiet = options.quiet;
    o.progress_interval = std::chrono::seconds(30);
    o.code_version = options.code_version;
    if (!options.quiet)
      fmt::print(stderr, "sandpile reproduce: study '{}' ({}), {} runs\n", s.study.name,
                 s.file.string(), s.study.runs.size());
    const auto summary = scheduler::run_sweep(s.study, o);
    if (!options.quiet)
      fmt::print(stderr, "sandpile reproduce: {}\n", scheduler::summary_text(summary));
    outcome.failed += summary.after.failed;
    if (summary.stop_signal != 0) {
      outcome.stop_signal = summary.stop_signal;
      return outcome;
    }
  }
  return outcome;
}

namespace {

// The quoted list of a study's run ids for an IN clause; ids are hex, so quoting is safe.
std::string id_list(const std::vector<LoadedStudy>& studies) {
  std::set<std::string> ids;
  for (const auto& s : studies)
    for (const auto& run : s.study.runs) ids.insert(run.id);
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "'" : ",'") + id + "'";
  return out.empty() ? "''" : out;
}

}  // namespace

std::vector<StudyCost> study_costs(const std::filesystem::path& database,
                                   const std::vector<LoadedStudy>& studies) {
  std::vector<StudyCost> out;
  const bool exists = std::filesystem::exists(database);
  std::optional<store::SqliteDb> db;
  if (exists) db.emplace(store::open_store_read_only(database));
  for (const auto& s : studies) {
    StudyCost c{s.study.name, s.file, s.study.runs.size()};
    if (db) {
      auto q = db->prepare(fmt::format(
          "SELECT coalesce(sum(status = 'done'), 0), coalesce(sum(status = 'failed'), 0), "
          "coalesce(sum(CASE WHEN status = 'done' THEN wall_s END), 0), "
          "(SELECT count(*) FROM drops d JOIN runs r ON r.id = d.run_id WHERE r.status = 'done' "
          "AND r.id IN ({0})), "
          "(SELECT coalesce(sum(settle_time_s), 0) FROM drops d JOIN runs r ON r.id = d.run_id "
          "WHERE r.status = 'done' AND r.id IN ({0})) FROM runs WHERE id IN ({0})",
          id_list({s})));
      if (q.step()) {
        c.done = q.column_int(0), c.failed = q.column_int(1), c.run_wall_s = q.column_double(2);
        c.drops = q.column_int(3), c.settle_sim_s = q.column_double(4);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

double sweep_span_s(const std::filesystem::path& database,
                    const std::vector<LoadedStudy>& studies) {
  if (!std::filesystem::exists(database)) return std::nan("");
  store::SqliteDb db = store::open_store_read_only(database);
  auto q = db.prepare(
      fmt::format("SELECT (julianday(max(finished)) - julianday(min(started))) * 86400 FROM runs "
                  "WHERE status = 'done' AND id IN ({})",
                  id_list(studies)));
  return q.step() ? q.column_double(0) : std::nan("");
}

}  // namespace sandpile::reproduce

namespace sandpile::reproduce {

std::vector<std::string> code_versions(const std::filesystem::path& database,
                                       const std::vector<LoadedStudy>& studies) {
  std::vector<std::string> out;
  if (!std::filesystem::exists(database)) return out;
  store::SqliteDb db = store::open_store_read_only(database);
  auto q = db.prepare(fmt::format(
      "SELECT DISTINCT coalesce(code_version, 'unknown') FROM runs WHERE status = 'done' AND id IN "
      "({}) ORDER BY 1",
      id_list(studies)));
  while (q.step()) out.push_back(q.column_text(0));
  return out;
}

}  // namespace sandpile::reproduce
