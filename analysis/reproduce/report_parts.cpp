// The helpers every figure's reproduction shares.
#include "analysis/reproduce/report_parts.hpp"

#include <cmath>

#include <fmt/format.h>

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
  return {id,
          heading,
          fmt::format("Not computed: {}.\n", why),
          {{heading, "(the figure's claims)", fmt::format("no result: {}", why),
            Verdict::undetermined, "not computed"}}};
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

}  // namespace sandpile::reproduce
