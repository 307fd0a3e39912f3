// `sandpile analyze accuracy RESULTS.sqlite`: the accuracy study (studies/accuracy/README.md).
// Per family of runs, one row per integrator and step (or settle and sleep thresholds), with
// its errors against the analytic restitution, energy conservation and the family's reference
// set, and its cost; and one work-precision picture per kind of error, error against time per
// run on log-log axes (CPU time of the probes, wall time of the piles), one curve per integrator.
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/db/accuracy_source.hpp"
#include "analysis/db/accuracy_table.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {
namespace {

constexpr const char* reference_rule =
    "reference of a family: finest step, then no sleeping, smallest v_rest, smallest sleep "
    "speed, longest sleep time, smallest wake speed, then gear6 > gear5 > gear4 > gear3 > "
    "verlet; compared seed by seed";

std::string steps_text(const AccuracySettings& s) {
  if (!std::isfinite(s.contact_steps)) return "?";
  return fmt::format("{:.1f}{}", s.contact_steps, s.capped ? "*" : "");
}

// "-" for a value that does not apply; errors in a width that lines up.
std::string value(double v, const char* format = "{:.3e}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("-");
}

using store::Json;

Json row_json(const AccuracyRow& r, const std::vector<AccuracyRun>& runs) {
  std::vector<std::string> ids;
  for (std::size_t i : r.runs) ids.push_back(runs[i].id);
  return {{"integrator", r.settings.integrator},
          {"contact_steps", r.settings.contact_steps},
          {"dt_capped", r.settings.capped},
          {"settings", r.settings.overrides},
          {"reference", r.reference},
          {"runs", ids},
          {"restitution_error", r.restitution_error},
          {"energy_drift", r.energy_drift},
          {"trajectory_error_m", r.trajectory_error_m},
          {"slope_deg", r.slope_deg},
          {"slope_seed_sd_deg", r.slope_seed_sd_deg},
          {"slope_diff_deg", r.slope_diff_deg},
          {"slope_diff_sem_deg", r.slope_diff_sem_deg},
          {"slope_rms_diff_deg", r.slope_rms_diff_deg},
          {"steps", r.steps},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s}};
}

Json result_json(const AccuracyTable& t, const std::vector<AccuracyRun>& runs) {
  Json families = Json::array();
  for (const AccuracyFamily& f : t.families) {
    Json rows = Json::array();
    for (std::size_t r : f.rows) rows.push_back(row_json(t.rows[r], runs));
    families.push_back({{"description", f.description},
                        {"kind", to_string(f.kind)},
                        {"step_sweep", f.step_sweep},
                        {"rows", rows}});
  }
  return {{"reference_rule", reference_rule}, {"families", families}, {"notes", t.notes}};
}

void print_probe_family(std::FILE* out, const AccuracyTable& t, const AccuracyFamily& f) {
  const double reference_steps = t.rows[f.reference_row].settings.contact_steps;
  fmt::print(out, "  {:<8} {:>8} {:>4}  {:>11} {:>11} {:>12} {:>10} {:>9} {:>9}  {}\n", "integr.",
             "t_c/dt", "runs", "|e/e_a - 1|", "max|dE|/E0", "traj. [m]", "steps", "cpu [s]",
             "wall [s]", "settings");
  for (std::size_t r : f.rows) {
    const AccuracyRow& row = t.rows[r];
    fmt::print(out, "  {:<8} {:>8} {:>4}  {:>11} {:>11} {:>12} {:>10.0f} {:>9} {:>9.3f}  {}{}\n",
               row.settings.integrator, steps_text(row.settings), row.runs.size(),
               value(row.restitution_error), value(row.energy_drift),
               row.reference ? std::string("ref") : value(row.trajectory_error_m), row.steps,
               value(row.cpu_s, "{:.4f}"), row.wall_s, row.settings.overrides,
               row.reference ? " (reference)"
               : row.settings.contact_steps == reference_steps
                   ? " (reference's step: traj. is no error estimate)"
                   : "");
  }
}

void print_pile_family(std::FILE* out, const AccuracyTable& t, const AccuracyFamily& f) {
  fmt::print(out, "  {:<8} {:>8} {:>4}  {:>8} {:>7}  {:>16} {:>8} {:>9}  {}\n", "integr.", "t_c/dt",
             "runs", "Φ [deg]", "±sd", "Φ-Φref ± sem", "rms", "wall [s]", "settings");
  for (std::size_t r : f.rows) {
    const AccuracyRow& row = t.rows[r];
    const std::string diff = row.reference ? std::string("ref")
                             : std::isfinite(row.slope_diff_deg)
                                 ? fmt::format("{:+.3f} ± {}", row.slope_diff_deg,
                                               value(row.slope_diff_sem_deg, "{:.3f}"))
                                 : std::string("-");
    fmt::print(out, "  {:<8} {:>8} {:>4}  {:>8.3f} {:>7}  {:>16} {:>8} {:>9.1f}  {}\n",
               row.settings.integrator, steps_text(row.settings), row.runs.size(), row.slope_deg,
               value(row.slope_seed_sd_deg, "{:.3f}"), diff,
               row.reference ? std::string("") : value(row.slope_rms_diff_deg, "{:.3f}"),
               row.wall_s, row.settings.overrides);
  }
}

void print_table(std::FILE* out, const DatabaseOptions& o, const AccuracyTable& t,
                 std::size_t runs) {
  fmt::print(out, "Accuracy against cost: {}, {} runs in {} families (per study)\n", o.database,
             runs, t.families.size());
  fmt::print(out, "{}\n", reference_rule);
  fmt::print(out,
             "t_c/dt: contact time over the step actually used (* capped by 0.8 × the "
             "stability bound)\n");
  for (std::size_t k = 0; k < t.families.size(); ++k) {
    const AccuracyFamily& f = t.families[k];
    fmt::print(out, "\nfamily {}: {} (measures {})\n", k, f.description, to_string(f.kind));
    if (f.kind == AccuracyKind::slope)
      print_pile_family(out, t, f);
    else
      print_probe_family(out, t, f);
  }
  for (const auto& note : t.notes) fmt::print(out, "note: {}\n", note);
}

const char* error_label(AccuracyKind kind) {
  switch (kind) {
    case AccuracyKind::restitution:
      return "mean |e/e_analytic - 1| over the pairs";
    case AccuracyKind::energy:
      return "max |E - E0| / E0, undamped";
    case AccuracyKind::trajectory:
      return "RMS position deviation from the reference [m]";
    case AccuracyKind::slope:
      return "RMS over seeds of Φ - Φ_ref [deg]";
  }
  return "";
}

// One picture per kind of error; a curve per integrator and contact crossing treatment (and
// family, when a kind has several),
// points from coarse to fine step. Reference rows measured against themselves are left out.
std::map<AccuracyKind, PlotSpec> plots(const AccuracyTable& t, const std::string& caption) {
  std::map<AccuracyKind, PlotSpec> specs;
  std::map<AccuracyKind, int> families_of_kind;
  for (const AccuracyFamily& f : t.families)
    if (f.step_sweep) ++families_of_kind[f.kind];
  for (std::size_t k = 0; k < t.families.size(); ++k) {
    const AccuracyFamily& f = t.families[k];
    if (!f.step_sweep) continue;
    PlotSpec& spec = specs[f.kind];
    spec.title = fmt::format("Work-precision: {}", error_label(f.kind));
    spec.x_label = f.kind == AccuracyKind::slope ? "wall time per run [s]"
                                                 : "CPU time per run [s] (integration only)";
    spec.y_label = error_label(f.kind);
    spec.caption = caption;
    spec.log_x = spec.log_y = true;
    std::map<std::string, LineSeries> curves;
    std::vector<std::string> order;
    const double reference_steps = t.rows[f.reference_row].settings.contact_steps;
    for (std::size_t r : f.rows) {  // rows are by integrator, then coarse to fine
      const AccuracyRow& row = t.rows[r];
      // At the reference's own step another integrator shares its contact-phase errors, so
      // its distance from the reference is no error estimate: left out of the picture.
      if (f.kind == AccuracyKind::trajectory && row.settings.contact_steps == reference_steps)
        continue;
      const double err = row.primary_error(f.kind);
      if (!(err > 0) || !std::isfinite(err) || !(row.cost_s() > 0)) continue;
      const std::string curve =
          row.settings.crossing == "step"
              ? row.settings.integrator
              : fmt::format("{}, crossing {}", row.settings.integrator, row.settings.crossing);
      auto [it, fresh] = curves.try_emplace(curve);
      if (fresh) {
        order.push_back(curve);
        it->second.title =
            families_of_kind[f.kind] > 1 ? fmt::format("{} (family {})", curve, k) : curve;
      }
      it->second.x.push_back(row.cost_s());
      it->second.y.push_back(err);
    }
    for (const auto& name : order) spec.lines.push_back(std::move(curves[name]));
  }
  return specs;
}

// Without --study or --run, each study of the file is its own table (a run in two studies is
// in both): a threshold study must not take the finest step of a step sweep as its reference.
void build(const DatabaseOptions& o, const AnalyzeIo& io, Selection& selection,
           AccuracyTable& table, std::vector<AccuracyRun>& runs) {
  std::vector<std::pair<std::string, std::vector<RunRow>>> parts;
  if (o.study.empty() && o.runs.empty()) {
    auto studies = studies_with_done_runs(o.database);
    if (!studies) cli::fail(io, "accuracy", studies.error());
    for (const std::string& study : *studies) {
      auto rows = selection.reader.select_runs({study, {}});
      if (!rows) cli::fail(io, "accuracy", rows.error());
      parts.emplace_back(fmt::format("study '{}': ", study), std::move(*rows));
    }
  }
  if (parts.empty()) parts.emplace_back(std::string(), selection.runs);
  for (auto& [label, rows] : parts) {
    auto part_runs = load_accuracy_runs(o.database, rows);
    if (!part_runs) cli::fail(io, "accuracy", part_runs.error());
    auto part = accuracy_table(*part_runs);
    if (!part) cli::fail(io, "accuracy", part.error());
    append_table(table, runs, std::move(*part), std::move(*part_runs), label);
  }
}

void run(const DatabaseOptions& o, const AnalyzeIo& io) {
  Selection selection = open_selection(o, io, "accuracy");
  AccuracyTable table;
  std::vector<AccuracyRun> runs;
  build(o, io, selection, table, runs);
  const AnalysisIdentity identity{"accuracy", "{}", selection.run_ids()};
  if (!o.json) print_table(io.out, o, table, runs.size());
  store_and_report(o, io, identity, result_json(table, runs));
  if (o.no_plot) return;
  for (const auto& [kind, spec] : plots(table, describe_source(o.database, identity.run_ids)))
    if (!spec.lines.empty())
      write_plot_or_fail(spec, plot_prefix(o, fmt::format("accuracy-{}", to_string(kind))), io,
                         "accuracy", o.json);
}

}  // namespace

void register_accuracy_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<DatabaseOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "accuracy", "Integrator and step against cost: errors, wall time, work-precision plots");
  add_database_options(*sub, *options);
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
