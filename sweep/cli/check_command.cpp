// `sandpile check STUDY.toml [--db RESULTS.sqlite] [--json]`: validates a study exactly as
// `run` does (sweep::validate_study) and shows what `run` would do — the runs, which are
// already done, what they cost in steps and in wall time — without running or writing anything
// (the database is opened read-only, and only if it exists).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sweep/cli/commands.hpp"
#include "sweep/cli/cost_guard.hpp"
#include "sweep/cli/exit_codes.hpp"
#include "sweep/cli/subcommand.hpp"
#include "sweep/scheduler/progress.hpp"
#include "sweep/store/json_dump.hpp"
#include "sweep/study/study.hpp"
#include "sweep/study/study_check.hpp"

namespace sandpile::cli {

namespace {

struct CheckOptions {
  std::string study;
  std::string database;
  bool json = false;
  bool force = false;  // check a study above the input limits, as `run --force` would run it
};

struct Totals {
  std::int64_t drops = 0;
  double steps_min = 0, steps_max = 0, disk_steps_min = 0, disk_steps_max = 0;
  void add(const SceneConfig& scene, const sweep::RunCost& c) {
    drops += scene.drop.grains;
    steps_min += c.steps_min;
    steps_max += c.steps_max;
    disk_steps_min += c.disk_steps_min;
    disk_steps_max += c.disk_steps_max;
  }
};

struct Report {
  sweep::Study study;
  sweep::StudyEstimate estimate;
  sweep::StoredStatus stored;
  Totals all, remaining;
  CostVerdict guard;  // the runs `run` would start, as run_command weighs them
  CostRate rate;
};

std::string status_of(const sweep::StoredStatus& stored, const std::string& id) {
  const auto it = stored.status_by_id.find(id);
  return it == stored.status_by_id.end() ? "new" : it->second;
}

std::string l_over_r_text(const SceneConfig& s) {
  return s.model == GrainModel::composite ? fmt::format("{}", s.grain.l_over_r) : "-";
}

std::string wall_text(const Totals& t, const CostRate& rate) {
  const WallTime w = wall_time(t.disk_steps_min, t.disk_steps_max, rate);
  return fmt::format("{} to {}", scheduler::duration_text(w.min_s),
                     scheduler::duration_text(w.max_s));
}

void print_text(const Report& r, const CheckOptions& o) {
  const sweep::Study& study = r.study;
  fmt::print("study '{}' ({}): {} runs\n", study.name, study.path, study.runs.size());
  const bool db = !o.database.empty();
  fmt::print("  {:<12}  {}{:>6}  {:>7}  {:<9}  {:>6}  {:>9}  {}\n", "id", db ? "status   " : "",
             "seed", "grains", "model", "L/r", "dt [s]", "label");
  for (std::size_t k = 0; k < study.runs.size(); ++k) {
    const auto& run = study.runs[k];
    const auto status = db ? fmt::format("{:<9}", status_of(r.stored, run.id)) : std::string();
    fmt::print("  {:<12}  {}{:>6}  {:>7}  {:<9}  {:>6}  {:>9.3g}  {}\n", run.id.substr(0, 12),
               status, run.seed, run.scene.drop.grains,
               run.scene.model == GrainModel::composite ? "composite" : "disk",
               l_over_r_text(run.scene), r.estimate.costs[k].dt_s, run.label);
  }
  if (db && !r.stored.database_exists) {
    fmt::print("database {} does not exist: no run is done yet (sandpile run creates it)\n",
               o.database);
  } else if (db) {
    const auto known = static_cast<std::int64_t>(r.stored.status_by_id.size());
    fmt::print(
        "database {}: {} of {} runs done ({} failed, {} running, {} pending, {} not in the "
        "database)\n",
        o.database, r.stored.count("done"), study.runs.size(), r.stored.count("failed"),
        r.stored.count("running"), r.stored.count("pending"),
        static_cast<std::int64_t>(study.runs.size()) - known);
  }
  if (r.stored.change) fmt::print("`sandpile run` would refuse it: {}\n", *r.stored.change);
  fmt::print("checkpoint every {} drops; snapshots at drops [{}]\n", study.checkpoint_every,
             fmt::join(study.snapshot_drops, ", "));
  const bool not_done = db && r.stored.database_exists;
  const auto line = [&](const char* what, const Totals& t) {
    fmt::print(
        "cost, {}: {} drops, {:.3g} to {:.3g} steps, {:.3g} to {:.3g} disk-steps; one core: {}\n",
        what, t.drops, t.steps_min, t.steps_max, t.disk_steps_min, t.disk_steps_max,
        wall_text(t, r.rate));
  };
  line("all runs", r.all);
  if (not_done) line("runs not done", r.remaining);
  fmt::print(
      "  (steps per drop from free fall plus settle window to the per-drop cap, over dt; "
      "disk-steps weight drop k by the k grains' disks; see sweep/study/study_check.hpp; wall "
      "time at {:.3g} disk-steps/s, {})\n",
      r.rate.disk_steps_per_s, r.rate.source);
  if (r.guard.needs_force()) {
    fmt::print(
        "warning: {}: the {} run(s) `sandpile run` would start need at least {} of one "
        "core; `sandpile run` asks for --force\n",
        study.path, r.guard.runs, scheduler::duration_text(r.guard.wall.min_s));
  }
  for (const std::string& warning : r.estimate.warnings) fmt::print("warning: {}\n", warning);
}

store::Json totals_json(const Totals& t, const CostRate& rate) {
  const WallTime w = wall_time(t.disk_steps_min, t.disk_steps_max, rate);
  return {{"drops", t.drops},
          {"steps_min", t.steps_min},
          {"steps_max", t.steps_max},
          {"disk_steps_min", t.disk_steps_min},
          {"disk_steps_max", t.disk_steps_max},
          {"core_s_min", w.min_s},
          {"core_s_max", w.max_s}};
}

void print_json(const Report& r, const CheckOptions& o) {
  using json = store::Json;
  json runs = json::array();
  for (std::size_t k = 0; k < r.study.runs.size(); ++k) {
    const auto& run = r.study.runs[k];
    runs.push_back({{"id", run.id},
                    {"label", run.label},
                    {"seed", run.seed},
                    {"grains", run.scene.drop.grains},
                    {"status", o.database.empty() ? json() : json(status_of(r.stored, run.id))},
                    {"dt_s", r.estimate.costs[k].dt_s},
                    {"params", json::parse(run.params_json)}});
  }
  json database;
  if (!o.database.empty()) {
    database = {{"path", o.database},
                {"exists", r.stored.database_exists},
                {"done", r.stored.count("done")},
                {"failed", r.stored.count("failed")},
                {"running", r.stored.count("running")},
                {"pending", r.stored.count("pending")},
                {"not_registered", r.study.runs.size() - r.stored.status_by_id.size()},
                {"study_change", r.stored.change ? json(*r.stored.change) : json()}};
  }
  const json report = {
      {"study", r.study.name},
      {"file", r.study.path},
      {"checkpoint_every", r.study.checkpoint_every},
      {"snapshots", r.study.snapshot_drops},
      {"runs", runs},
      {"database", database},
      {"cost",
       {{"all", totals_json(r.all, r.rate)}, {"not_done", totals_json(r.remaining, r.rate)}}},
      {"disk_steps_per_s", {{"value", r.rate.disk_steps_per_s}, {"source", r.rate.source}}},
      {"run_needs_force", r.guard.needs_force()},
      {"warnings", r.estimate.warnings}};
  fmt::print("{}\n", store::dump_json(report));
}

void run_check(const CheckOptions& o) {
  sweep::InputLimits limits;
  limits.lifted = o.force;
  Report r{sweep::load_study(o.study, limits), {}, {}, {}, {}, {}, {}};
  r.estimate = sweep::validate_study(r.study);
  if (!o.database.empty()) r.stored = sweep::read_stored_status(o.database, r.study);
  for (std::size_t k = 0; k < r.study.runs.size(); ++k) {
    const auto& run = r.study.runs[k];
    r.all.add(run.scene, r.estimate.costs[k]);
    if (status_of(r.stored, run.id) != "done") r.remaining.add(run.scene, r.estimate.costs[k]);
  }
  r.guard = weigh_runs(r.study, r.estimate, r.stored, o.database);
  r.rate = r.guard.runs > 0 ? r.guard.rate : cost_rate(o.database);
  if (o.json)
    print_json(r, o);
  else
    print_text(r, o);
  // `run` refuses a study changed under its stored name with exit 1; so does its dry run.
  if (r.stored.change) throw CLI::RuntimeError(exit_code::error);
}

}  // namespace

void register_check_command(CLI::App& app) {
  const auto [cmd, options] = add_subcommand_with<CheckOptions>(
      app, "check",
      "Validate a study file (as run does) and show its runs, those already done, and their "
      "cost in steps and in wall time",
      [](const CheckOptions& o) { run_check(o); });
  add_study_argument(*cmd, options->study);
  cmd->add_option("--db", options->database,
                  "Result store to compare with (opened read-only; never created)");
  cmd->add_flag("--json", options->json, "Print the report as JSON");
  cmd->add_flag("--force", options->force,
                "Check a study above the input limits (1000 values an axis, 100000 runs), as "
                "`run --force` runs it");
}

}  // namespace sandpile::cli
