// The command: which variant, where the studies, database and report are, and the order of the
// steps (load every study first, so a mistake in one stops before anything runs; run; analyse;
// write). Exit status as `sandpile run`: 0, 3 when some run failed (the report is still
// written), 128 + signal when stopped (it is not).
#include "analysis/reproduce/reproduce_command.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/report_writer.hpp"
#include "analysis/reproduce/study_runner.hpp"
#include "engine/scene/scene_error.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/study/run_identity.hpp"

namespace sandpile::reproduce {
namespace {

struct Options {
  bool quick = false, medium = false, ci = false, no_run = false, quiet = false;
  std::string db, out, only, why, studies = "studies/paper";
  int threads = 0;
  std::size_t bootstrap = 1000;
};

FigureSection figure_section(FigureId id, const ReproduceContext& ctx,
                             const std::vector<std::string>& studies) {
  switch (id) {
    case FigureId::fig2:
      return reproduce_fig2(ctx, studies);
    case FigureId::fig3:
      return reproduce_fig3(ctx, studies);
    case FigureId::fig5_6:
      return reproduce_fig5_6(ctx, studies);
    case FigureId::fig7:
      return reproduce_fig7(ctx, studies);
    case FigureId::fig8:
      return reproduce_fig8(ctx, studies);
    case FigureId::fig10:
      return reproduce_fig10(ctx);
    case FigureId::fig11:
      return reproduce_fig11(ctx, studies);
  }
  return missing_section(id, "?", "unknown figure");
}

// Every measured row names the integrator of its runs; the figures that compare sets name it
// per set themselves, the others take the one of all their runs.
FigureSection section_of(FigureId id, const ReproduceContext& ctx,
                         const std::vector<std::string>& studies) {
  FigureSection section = figure_section(id, ctx, studies);
  if (studies.empty() || !std::filesystem::exists(ctx.database)) return section;
  auto reader = analysis::db::ResultsReader::open(ctx.database);
  if (!reader) return section;
  const std::string integrator =
      integrator_of(ctx.database, done_runs_of(*reader, studies, ctx.run_ids).runs);
  for (auto& row : section.rows)
    if (row.integrator.empty()) row.integrator = integrator;
  return section;
}

std::string command_text(const Options& o, Variant variant) {
  std::string c = "sandpile reproduce";
  if (variant == Variant::medium) c += " --medium";
  if (variant == Variant::quick) c += " --quick";
  if (variant == Variant::ci) c += " --ci";
  if (!o.only.empty()) c += " --only " + o.only;
  if (o.bootstrap != 1000) c += fmt::format(" --bootstrap {}", o.bootstrap);
  return c;
}

void run(const Options& o) {
  const auto started = std::chrono::steady_clock::now();
  if (o.quick + o.medium + o.ci > 1)
    throw CLI::ValidationError("--quick, --medium and --ci", "choose one variant");
  const Variant variant = o.ci       ? Variant::ci
                          : o.quick  ? Variant::quick
                          : o.medium ? Variant::medium
                                     : Variant::full;
  auto figures = parse_figure_list(o.only);
  if (!figures) {
    fmt::print(stderr, "sandpile reproduce: {}\n", figures.error().message);
    throw CLI::RuntimeError(2);
  }
  const std::filesystem::path studies_dir = o.studies;
  if (!std::filesystem::is_directory(studies_dir)) {
    fmt::print(stderr,
               "sandpile reproduce: --studies {}: no such directory (run from the repository root "
               "or give --studies PATH/studies/paper)\n",
               o.studies);
    throw CLI::RuntimeError(2);
  }
  const std::filesystem::path out = o.out.empty() ? studies_dir : std::filesystem::path(o.out);
  const std::filesystem::path db =
      o.db.empty() ? studies_dir / (variant == Variant::full
                                        ? std::string("paper.sqlite")
                                        : fmt::format("paper-{}.sqlite", variant_name(variant)))
                   : std::filesystem::path(o.db);
  std::vector<LoadedStudy> studies;
  try {
    studies = load_figure_studies(*figures, variant, studies_dir);
  } catch (const SceneError& e) {
    fmt::print(stderr, "sandpile reproduce: {}\n", e.what());
    throw CLI::RuntimeError(2);
  }
  const unsigned threads = o.threads > 0 ? static_cast<unsigned>(o.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  SweepOutcome outcome;
  if (!o.no_run) {
    if (db.has_parent_path()) std::filesystem::create_directories(db.parent_path());
    SweepOptions sweep{db, static_cast<int>(threads), o.quiet, "unknown"};
#ifdef SANDPILE_VERSION
    sweep.code_version = SANDPILE_VERSION;
#endif
    outcome = run_figure_studies(studies, sweep);
    if (outcome.stop_signal != 0) {
      fmt::print(stderr,
                 "sandpile reproduce: stopped by signal {}; run the same command to resume (no "
                 "report written)\n",
                 outcome.stop_signal);
      throw CLI::RuntimeError(128 + outcome.stop_signal);
    }
  }
  std::filesystem::create_directories(out);
  ReproduceContext ctx;
  ctx.variant = variant;
  ctx.database = db;
  ctx.report_dir = out;
  ctx.figures_dir = out / figures_dir_name(variant);
  ctx.threads = threads;
  ctx.bootstrap_replicates = o.bootstrap;
  for (const auto& s : studies)
    for (const auto& run : s.study.runs) ctx.run_ids.insert(run.id);
  ReportInputs report;
  report.variant = variant;
  report.command = command_text(o, variant);
  report.database = db;
  report.bootstrap_replicates = o.bootstrap;
  report.model_version = std::string(sweep::model_version());
  for (FigureId id : *figures) {
    std::vector<std::string> names;
    for (const auto& s : studies)
      if (s.figure == id) names.push_back(s.study.name);
    if (!o.quiet) fmt::print(stderr, "sandpile reproduce: analysing {}\n", figure(id).key);
    report.sections.push_back(section_of(id, ctx, names));
  }
  // The follow-up studies are not run here (each is its own long `sandpile run`); their stores
  // are read as they are.
  report.follow_ups = reproduce_follow_ups(
      {variant, studies_dir, o.why.empty() ? studies_dir / "why" : std::filesystem::path(o.why),
       &ctx});
  report.costs = study_costs(db, studies);
  report.sweep_span_s = sweep_span_s(db, studies);
  report.code_versions = code_versions(db, studies);
  const auto file = out / report_file_name(variant);
  {
    std::ofstream report_out(file);
    report_out << report_markdown(report);
    if (!report_out.good()) {
      fmt::print(stderr, "sandpile reproduce: cannot write {}\n", file.string());
      throw CLI::RuntimeError(1);
    }
  }
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  fmt::print(stderr, "sandpile reproduce: wrote {} ({}); this invocation took {:.0f} s\n",
             file.string(), verdict_summary(report.sections), took);
  if (outcome.failed > 0) {
    fmt::print(stderr,
               "sandpile reproduce: {} run(s) failed; `sandpile status {}` lists the reasons\n",
               outcome.failed, db.string());
    throw CLI::RuntimeError(3);
  }
}

}  // namespace

void register_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Run the paper's studies (resumable), analyse them and write REPORT.md with figures and "
      "the table of paper against ours (studies/paper/README.md)");
  auto* quick = cmd->add_flag("--quick", o->quick,
                              "Small piles, few seeds: tens of minutes on 2 cores; not the "
                              "paper's regime");
  auto* medium = cmd->add_flag("--medium", o->medium,
                               "Sized to decide the paper's claims (studies/paper/README.md): "
                               "about 8 h of 2 cores")
                     ->excludes(quick);
  cmd->add_flag("--ci", o->ci, "The smallest form, a few minutes: proves the path works")
      ->excludes(quick)
      ->excludes(medium);
  cmd->add_option("--db", o->db,
                  "Result store (default: STUDIES/paper.sqlite, paper-medium.sqlite, "
                  "paper-quick.sqlite, paper-ci.sqlite)");
  cmd->add_option("--why", o->why,
                  "Directory of the follow-up stores (default: STUDIES/why); the report names them "
                  "by their place in the repository, so copies elsewhere give the same text");
  cmd->add_option("--out", o->out, "Directory of the report and its figures (default: STUDIES)");
  cli::default_in_words(cmd->add_option("--threads", o->threads,
                                        "Worker threads for runs and bootstraps (default: all "
                                        "cores)"))
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--only", o->only, "Comma-separated figures, e.g. fig3,fig11 (default: all)");
  cmd->add_option("--studies", o->studies, "The studies/paper directory")->capture_default_str();
  cmd->add_option("--bootstrap", o->bootstrap,
                  "Bootstrap replicates of the power-law fits (0 skips them)")
      ->capture_default_str();
  cmd->add_flag("--no-run", o->no_run, "Run nothing: report what the database holds now");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  cmd->callback([o] { run(*o); });
}

}  // namespace sandpile::reproduce
