// The reproduction's studies: loaded from the variant's files, run through the ordinary
// scheduler (so a reproduction resumes like any `sandpile run`), and their cost read back from
// the database, where it is stable: re-running on a finished database changes none of it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/reproduce/figure_registry.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {

struct LoadedStudy {
  FigureId figure;
  std::filesystem::path file;
  sweep::Study study;
};

// Every study file of the figures, in figure order. Throws SceneError naming file, line and key.
std::vector<LoadedStudy> load_figure_studies(const std::vector<FigureId>& figures, Variant variant,
                                             const std::filesystem::path& studies_dir);

struct SweepOptions {
  std::filesystem::path database;
  int threads = 0;
  bool quiet = false;
  std::string code_version = "unknown";
};

struct SweepOutcome {
  int stop_signal = 0;      // the signal that stopped it; the report is then not written
  std::int64_t failed = 0;  // runs of these studies that are failed after the sweep
};

// Runs the studies one after the other, the largest first; each study is one `sandpile run`.
// Runs shared between studies are run once.
SweepOutcome run_figure_studies(const std::vector<LoadedStudy>& studies,
                                const SweepOptions& options);

struct StudyCost {
  std::string study;
  std::filesystem::path file;
  std::size_t planned = 0;  // runs in the study file
  std::int64_t done = 0, failed = 0;
  std::int64_t drops = 0;   // drop events of the done runs
  double run_wall_s = 0;    // Σ runs.wall_s of the done runs, s
  double settle_sim_s = 0;  // Σ simulated time of their drops, s
};

// Read-only; a database that does not exist yet gives zero costs.
std::vector<StudyCost> study_costs(const std::filesystem::path& database,
                                   const std::vector<LoadedStudy>& studies);

// From the first start to the last finish of the done runs of these studies (runs.started and
// runs.finished), s: the wall time of the sweep when it ran in one go. NaN without done runs.
double sweep_span_s(const std::filesystem::path& database, const std::vector<LoadedStudy>& studies);

}  // namespace sandpile::reproduce

namespace sandpile::reproduce {

// The distinct runs.code_version of the done runs of these studies, sorted.
std::vector<std::string> code_versions(const std::filesystem::path& database,
                                       const std::vector<LoadedStudy>& studies);

}  // namespace sandpile::reproduce
