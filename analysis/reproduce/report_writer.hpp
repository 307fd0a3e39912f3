// REPORT.md: the summary table of SPEC section 7 (paper against ours, with the agreement rule),
// the cost of the runs, one section per figure, and where we depart from the paper. Every
// number comes from the database or the geometry, and nothing in the text depends on when or
// how fast it was written, so a re-run on the same database writes the same file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/reproduce/follow_up_registry.hpp"
#include "analysis/reproduce/report_parts.hpp"
#include "analysis/reproduce/study_runner.hpp"

namespace sandpile::reproduce {

struct ReportInputs {
  Variant variant = Variant::quick;
  std::string command;  // how to regenerate this report
  std::filesystem::path database;
  std::vector<StudyCost> costs;
  double sweep_span_s = 0;
  std::vector<std::string> code_versions;
  std::string model_version;  // SANDPILE_MODEL_VERSION of the build: only its runs are reported
  std::size_t bootstrap_replicates = 0;
  std::vector<FigureSection> sections;
  std::vector<FollowUpSection> follow_ups;  // follow_up_registry.hpp, analysed from their stores
};

std::string report_markdown(const ReportInputs& inputs);

// "14 rows: 9 reproduced, 3 not reproduced, 2 undetermined, 1 erratum, 1 not meaningful" (the
// last two only when there are such rows).
std::string verdict_summary(const std::vector<FigureSection>& sections);

// The report's file name in its directory: REPORT.md, REPORT-quick.md, REPORT-ci.md.
std::string report_file_name(Variant variant);
// The figures' directory name beside it: figures, figures-quick, figures-ci.
std::string figures_dir_name(Variant variant);

}  // namespace sandpile::reproduce
