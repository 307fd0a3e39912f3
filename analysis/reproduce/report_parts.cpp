// The helpers every figure's reproduction shares.
#include "analysis/reproduce/report_parts.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/seeds_to_decide.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::reproduce {

std::string ReproduceContext::link(const std::filesystem::path& image) const {
  return std::filesystem::relative(image, report_dir).generic_string();
}

std::string ReproduceContext::plot(const analysis::PlotSpec& spec, const std::string& name,
                                   const std::string& alt) const {
  std::filesystem::create_directories(figures_dir);
  const auto files = analysis::write_plot(spec, figures_dir / name);
  if (!files) return fmt::format("*(plot {} not drawn: {})*", name, files.error().message);
  return fmt::format("![{}]({})", alt, link(files->png));
}

StudyRuns done_runs_of(analysis::db::ResultsReader& reader, const std::vector<std::string>& studies,
                       const std::set<std::string>& run_ids) {
  StudyRuns out;
  for (const auto& study : studies) {
    auto runs = reader.select_runs({study, {}});
    if (!runs) {
      out.missing.push_back(study);
      continue;
    }
    std::erase_if(*runs, [&](const analysis::db::RunRow& r) { return !run_ids.contains(r.id); });
    if (runs->empty()) {
      out.missing.push_back(study);
      continue;
    }
    for (auto& run : *runs) {
      bool seen = false;  // a run shared with an earlier study counts once
      for (const auto& r : out.runs) seen = seen || r.id == run.id;
      if (!seen) out.runs.push_back(std::move(run));
    }
  }
  return out;
}

FigureSection missing_section(FigureId id, const std::string& heading, const std::string& why) {
  // Its claims are not dropped from the table: they are undetermined until the runs exist.
  return {
      id,
      heading,
      fmt::format("Not computed: {}.\n", why),
      {{heading, "(the figure's claims)", fmt::format("no result: {}", why), Verdict::undetermined,
        "not computed", "the figure's runs, which the same command without --no-run runs"}}};
}

std::string integrator_of(const std::filesystem::path& database,
                          const std::vector<analysis::db::RunRow>& runs) {
  if (runs.empty() || !std::filesystem::exists(database)) return "";
  store::SqliteDb db = store::open_store_read_only(database);
  auto q = db.prepare(
      "SELECT coalesce(json_extract(params_json, '$.scene.integrator'), ''), "
      "coalesce(json_extract(params_json, '$.scene.steps_per_contact'), 0) FROM runs WHERE id = "
      "?1");
  std::set<std::string> names;
  for (const auto& run : runs) {
    q.reset();
    q.bind_all(std::string_view(run.id));
    if (!q.step()) continue;
    const std::string integrator = q.column_text(0);
    const auto steps = q.column_int(1);
    std::string name = integrator == "verlet"  ? "Verlet"
                       : integrator == "gear6" ? "Gear-6"
                       : integrator.empty()    ? "the scene's integrator"
                                               : integrator;
    if (steps > 0) name += fmt::format(" at t_c/{}", steps);
    names.insert(name);
  }
  return fmt::format("{}", fmt::join(names, " and "));
}

std::string value_pm(double value, double error, int digits, std::string_view unit) {
  if (!std::isfinite(value)) return "n/a";
  if (!std::isfinite(error)) return fmt::format("{:.{}f}{} (no error)", value, digits, unit);
  return fmt::format("{:.{}f} ± {:.{}f}{}", value, digits, error, digits, unit);
}

std::string interval_text(analysis::Interval ci95, int digits) {
  if (!std::isfinite(ci95.low) || !std::isfinite(ci95.high)) return "n/a";
  return fmt::format("[{:.{}f}, {:.{}f}]", ci95.low, digits, ci95.high, digits);
}

std::string to_decide_text(std::optional<std::size_t> needed, std::size_t have,
                           std::string_view unit) {
  if (!needed)
    return fmt::format(
        "more than {} {} would be needed at 80 % power: the measured value lies at "
        "the boundary of the decision",
        analysis::max_seeds, unit);
  if (*needed <= have)
    return fmt::format(
        "{} {} would decide it at 80 % power from the measured spread; {} are done, "
        "so the measured value sits near a boundary by chance",
        *needed, unit, have);
  return fmt::format(
      "{} more {} ({} in all) would decide it at 80 % power, from the measured "
      "spread",
      *needed - have, unit, *needed);
}

}  // namespace sandpile::reproduce
