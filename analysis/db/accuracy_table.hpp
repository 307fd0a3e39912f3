// The numbers of `analyze accuracy`: runs grouped into families (the same scene apart from the
// accuracy knobs: integrator, step, settle threshold, sleeping and its thresholds), and within
// a family one row per parameter set (the contact's crossing treatment counts as a knob), measured
// against the family's most careful set.
//
// The reference of a family is its set with, in this order of precedence: the finest step
// (largest t_c/dt actually used), no sleeping, the smallest v_rest, the smallest sleep speed,
// the longest sleep time, the smallest wake speed, and then the integrator gear6, gear5, gear4,
// gear3, verlet. Trajectories and slopes are compared with the reference run of the same seed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/db/accuracy_source.hpp"
#include "analysis/result.hpp"

namespace sandpile::analysis::db {

// The knobs of one parameter set; a value the parameters leave implicit is the engine default.
struct AccuracySettings {
  std::string integrator = "gear6";
  std::string crossing = "step";  // contact.crossing: a treatment of the contact, not a step
  double contact_steps = 0;       // t_c/dt actually used (results.contact_steps); NaN when absent
  bool capped = false;            // the stability bound lowered the automatic step
  bool sleeping = false;
  double v_rest_m_s = 0;
  double sleep_speed_m_s = 0, sleep_time_s = 0, wake_speed_m_s = 0;
  std::string overrides;  // the knobs the parameters set besides integrator and step, as text
};

// What a family measures first (the column of its work-precision picture).
enum class AccuracyKind { restitution, energy, trajectory, slope };
const char* to_string(AccuracyKind kind);

struct AccuracyRow {
  std::size_t family = 0;
  AccuracySettings settings;
  std::vector<std::size_t> runs;  // indices into the input, ordered by seed
  bool reference = false;
  double restitution_error = 0;   // mean |e/e_analytic − 1| over pairs and seeds
  double energy_drift = 0;        // max |E − E0|/|E0|, mean over seeds (undamped scenes)
  double trajectory_error_m = 0;  // RMS over seeds of the RMS deviation from the reference
  double slope_deg = 0, slope_seed_sd_deg = 0;  // Φ over seeds (slope_mean_deg of each run)
  // Φ − Φ_ref paired by seed: mean, its standard error, and root mean square.
  double slope_diff_deg = 0, slope_diff_sem_deg = 0, slope_rms_diff_deg = 0;
  double wall_s = 0;  // mean over seeds
  double cpu_s = 0;   // probes: mean thread CPU time of the integration (results.cpu_s); else NaN
  // What a run costs: CPU time where it was measured (probes), else wall time (piles).
  double cost_s() const;
  double steps = 0;  // mean integration steps over seeds
  // The error plotted against wall time: the family kind's column (slope: the RMS difference).
  double primary_error(AccuracyKind kind) const;
};

struct AccuracyFamily {
  AccuracyKind kind = AccuracyKind::trajectory;
  std::string description;  // e.g. "probe: 8 disk bodies, until 0.004 s"
  std::vector<std::size_t> rows;
  std::size_t reference_row = 0;
  bool step_sweep = false;  // its sets differ in integrator or step (a work-precision curve)
};

struct AccuracyTable {
  std::vector<AccuracyFamily> families;
  std::vector<AccuracyRow> rows;
  std::vector<std::string> notes;  // comparisons that could not be made, and why
};

// Errors only for inputs no study produces (a probe's trajectory that does not match its
// reference in instants or disks); a missing reference run of one seed is a note and NaN.
Result<AccuracyTable> accuracy_table(const std::vector<AccuracyRun>& runs);

// Appends the table of `part_runs` (one study) to `into`, whose rows index `into_runs`; the
// part's families are described with `label` in front.
void append_table(AccuracyTable& into, std::vector<AccuracyRun>& into_runs, AccuracyTable part,
                  std::vector<AccuracyRun> part_runs, const std::string& label);

}  // namespace sandpile::analysis::db
