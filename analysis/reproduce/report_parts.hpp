// What each figure's reproduction hands to the report: rows of the summary table (SPEC 7), a
// section of text with its images, and the shared context they are computed in.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "analysis/db/analysis_record.hpp"
#include "analysis/db/results_reader.hpp"
#include "analysis/db/slope_statistics.hpp"
#include "analysis/plot.hpp"
#include "analysis/reproduce/agreement.hpp"
#include "analysis/reproduce/figure_registry.hpp"

namespace sandpile::reproduce {

struct TableRow {
  // A constructor rather than an aggregate: most rows give the first five fields only, and the
  // last two are filled afterwards.
  TableRow() = default;
  TableRow(std::string quantity_, std::string paper_, std::string ours_, Verdict verdict_,
           std::string note_ = "", std::string to_decide_ = "", std::string integrator_ = "")
      : quantity(std::move(quantity_)),
        paper(std::move(paper_)),
        ours(std::move(ours_)),
        verdict(verdict_),
        note(std::move(note_)),
        to_decide(std::move(to_decide_)),
        integrator(std::move(integrator_)) {}

  std::string quantity;
  std::string paper;
  std::string ours;
  Verdict verdict = Verdict::undetermined;
  std::string note;  // why, in a few words, or what limits the comparison
  // For an undetermined row: how many seeds (or which size) would decide it at 80 % power from
  // the spread measured, or why none would (seeds_to_decide.hpp). Printed in its list.
  std::string to_decide;
  // The integrator of the runs the row is computed from ("Verlet at t_c/10", "Gear-6"); empty
  // for rows from the geometry alone.
  std::string integrator;
};

struct FigureSection {
  FigureId id;
  std::string heading;
  std::string body;  // markdown, images included
  std::vector<TableRow> rows;
};

struct ReproduceContext {
  Variant variant = Variant::quick;
  std::filesystem::path database;
  std::filesystem::path report_dir;      // where REPORT*.md goes
  std::filesystem::path figures_dir;     // report_dir / figures-<variant>
  std::vector<std::string> study_names;  // per figure study file, filled when loaded
  // The run ids of the loaded studies as this build plans them. A store may also hold runs of
  // the same studies from another model version (other ids); those are not this model's
  // results and are left out.
  std::set<std::string> run_ids;
  unsigned threads = 1;
  std::size_t bootstrap_replicates = 1000;

  // The image path as the report links it (relative to the report).
  std::string link(const std::filesystem::path& image) const;
  // Writes the plot as figures_dir/name.png (and its .svg, .dat, .gp); the markdown image line,
  // or an explanation when gnuplot failed.
  std::string plot(const analysis::PlotSpec& spec, const std::string& name,
                   const std::string& alt) const;
};

// Selected done runs of some studies, in study order; studies without done runs are named.
struct StudyRuns {
  std::vector<analysis::db::RunRow> runs;
  std::vector<std::string> missing;  // studies with no done run in the database
};
StudyRuns done_runs_of(analysis::db::ResultsReader& reader, const std::vector<std::string>& studies,
                       const std::set<std::string>& run_ids);

// A figure section that could not be computed: its heading, the reason, and one undetermined row.
FigureSection missing_section(FigureId id, const std::string& heading, const std::string& why);

// Numbers as the report prints them: fixed digits so that the text is the same every time.
// "21.3 ± 0.4°" (unit "°"), "21.3° (no error)", "n/a" for NaN.
// The integrators of these runs as the report names them, from their params_json
// (scene.integrator, scene.steps_per_contact): "Gear-6", "Verlet at t_c/10", joined by " and "
// when they differ.
std::string integrator_of(const std::filesystem::path& database,
                          const std::vector<analysis::db::RunRow>& runs);

std::string value_pm(double value, double error, int digits, std::string_view unit = "");
std::string interval_text(analysis::Interval ci95, int digits);  // "[−0.02, 0.01]"

// "5 more seeds (10 in all) would decide it at 80 % power, from the measured spread", or, for no
// answer, that more than analysis::max_seeds would be needed. unit: "seeds", "pairs",
// "seeds per shape".
std::string to_decide_text(std::optional<std::size_t> needed, std::size_t have,
                           std::string_view unit);

}  // namespace sandpile::reproduce
