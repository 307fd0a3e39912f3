// Families, sets, references and the per-set errors of `analyze accuracy`.
#include "analysis/db/accuracy_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "engine/scene/scene_config.hpp"

namespace sandpile::analysis::db {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Keys an accuracy study varies; everything else makes the family.
bool is_knob(const std::string& key, const std::string& value) {
  static const std::set<std::string> knobs = {"scene.integrator", "scene.steps_per_contact",
                                              "scene.dt",         "drop.v_rest",
                                              "sleep.speed",      "sleep.time",
                                              "sleep.wake_speed", "sleep.wake_force",
                                              "contact.crossing"};
  return knobs.contains(key) || (key == "scene.effects[]" && value == "sleeping");
}

// Sorted "key=value" lines: equal for runs with equal parameters, whatever the leaf order.
std::string key_of(const AccuracyRun& run, bool family) {
  std::vector<std::string> lines;
  for (const auto& [k, v] : run.params)
    if (!family || !is_knob(k, v)) lines.push_back(k + "=" + v);
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

const std::string* param(const AccuracyRun& run, const std::string& key) {
  const auto it = run.params.find(key);
  return it == run.params.end() ? nullptr : &it->second;
}

double number_or(const AccuracyRun& run, const std::string& key, double fallback) {
  const std::string* v = param(run, key);
  return v ? std::stod(*v) : fallback;
}

double result_or_nan(const AccuracyRun& run, const std::string& name) {
  const auto it = run.results.find(name);
  return it == run.results.end() ? nan : it->second;
}

AccuracySettings settings_of(const AccuracyRun& run) {
  const SceneConfig defaults;
  const SleepParams& sleep = params_of<Sleeping>(defaults);
  AccuracySettings s;
  if (const std::string* v = param(run, "scene.integrator")) s.integrator = *v;
  if (const std::string* v = param(run, "contact.crossing")) s.crossing = *v;
  s.contact_steps = result_or_nan(run, "contact_steps");
  s.capped = result_or_nan(run, "dt_capped") == 1;
  const auto [first, last] = run.params.equal_range("scene.effects[]");
  s.sleeping = std::any_of(first, last, [](const auto& kv) { return kv.second == "sleeping"; });
  s.v_rest_m_s = number_or(run, "drop.v_rest", defaults.drop.v_rest_m_s);
  s.sleep_speed_m_s = number_or(run, "sleep.speed", sleep.sleep_speed_m_s);
  s.sleep_time_s = number_or(run, "sleep.time", sleep.sleep_time_s);
  s.wake_speed_m_s = number_or(run, "sleep.wake_speed", sleep.wake_speed_m_s);
  for (const char* key : {"scene.dt", "drop.v_rest", "sleep.speed", "sleep.time",
                          "sleep.wake_speed", "sleep.wake_force", "contact.crossing"})
    if (const std::string* v = param(run, key))
      s.overrides += fmt::format("{}{}={}", s.overrides.empty() ? "" : " ", key, *v);
  if (!s.sleeping && run.grains > 0)
    s.overrides += fmt::format("{}no sleeping", s.overrides.empty() ? "" : " ");
  return s;
}

int integrator_rank(const std::string& name) {
  static const std::vector<std::string> order = {"gear6", "gear5", "gear4", "gear3", "verlet"};
  const auto it = std::find(order.begin(), order.end(), name);
  return static_cast<int>(it - order.begin());
}

// Smaller is more careful; NaN steps sort last.
auto carefulness(const AccuracySettings& s) {
  const double steps = std::isfinite(s.contact_steps) ? -s.contact_steps : 0.0;
  return std::make_tuple(steps, s.sleeping, s.v_rest_m_s, s.sleep_speed_m_s, -s.sleep_time_s,
                         s.wake_speed_m_s, integrator_rank(s.integrator));
}

bool undamped(const AccuracyRun& run) {
  const auto [first, last] = run.params.equal_range("scene.effects[]");
  const bool friction =
      std::any_of(first, last, [](const auto& kv) { return kv.second == "friction"; });
  const bool composite = !param(run, "scene.model") || *param(run, "scene.model") == "composite";
  return !friction && number_or(run, "material.gamma", 1) == 0 &&
         (!composite || number_or(run, "material.gamma_sp", 1) == 0);
}

std::string describe(const AccuracyRun& run) {
  const std::string model = param(run, "scene.model") ? *param(run, "scene.model") : "composite";
  if (run.grains > 0)
    return fmt::format("pile: {} grains, {}, L/r = {}", run.grains, model,
                       number_or(run, "grain.L_over_r", 4));
  std::set<std::string> bodies;
  for (const auto& [k, v] : run.params)
    if (k.starts_with("body[")) bodies.insert(k.substr(0, k.find(']') + 1));
  return fmt::format("probe: {} {} bodies, {} s{}", bodies.size(), model,
                     number_or(run, "run.until", nan), undamped(run) ? ", undamped" : "");
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return nan;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return nan;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double rms(const std::vector<double>& v) {
  if (v.empty()) return nan;
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

const char* to_string(AccuracyKind kind) {
  switch (kind) {
    case AccuracyKind::restitution:
      return "restitution";
    case AccuracyKind::energy:
      return "energy";
    case AccuracyKind::trajectory:
      return "trajectory";
    case AccuracyKind::slope:
      return "slope";
  }
  return "?";
}

double AccuracyRow::primary_error(AccuracyKind kind) const {
  switch (kind) {
    case AccuracyKind::restitution:
      return restitution_error;
    case AccuracyKind::energy:
      return energy_drift;
    case AccuracyKind::trajectory:
      return trajectory_error_m;
    case AccuracyKind::slope:
      return slope_rms_diff_deg;
  }
  return nan;
}

double AccuracyRow::cost_s() const {
  return std::isfinite(cpu_s) ? cpu_s : wall_s;
}

Result<AccuracyTable> accuracy_table(const std::vector<AccuracyRun>& runs) {
  AccuracyTable table;
  std::vector<std::string> family_keys, set_keys;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string fk = key_of(runs[i], true), sk = key_of(runs[i], false);
    auto f = static_cast<std::size_t>(std::find(family_keys.begin(), family_keys.end(), fk) -
                                      family_keys.begin());
    if (f == family_keys.size()) {
      family_keys.push_back(fk);
      AccuracyFamily family;
      family.description = describe(runs[i]);
      family.kind = runs[i].grains > 0 ? AccuracyKind::slope
                    : std::isfinite(result_or_nan(runs[i], "restitution_error_abs_mean"))
                        ? AccuracyKind::restitution
                    : undamped(runs[i]) ? AccuracyKind::energy
                                        : AccuracyKind::trajectory;
      table.families.push_back(std::move(family));
    }
    auto r = static_cast<std::size_t>(std::find(set_keys.begin(), set_keys.end(), sk) -
                                      set_keys.begin());
    if (r == set_keys.size()) {
      set_keys.push_back(sk);
      AccuracyRow row;
      row.family = f;
      row.settings = settings_of(runs[i]);
      table.families[f].rows.push_back(table.rows.size());
      table.rows.push_back(std::move(row));
    }
    table.rows[r].runs.push_back(i);
  }
  for (AccuracyRow& row : table.rows)
    std::stable_sort(row.runs.begin(), row.runs.end(),
                     [&](std::size_t a, std::size_t b) { return runs[a].seed < runs[b].seed; });

  for (std::size_t f = 0; f < table.families.size(); ++f) {
    AccuracyFamily& family = table.families[f];
    // Steps above the stability bound are all capped to the same step: one row says it.
    std::vector<std::size_t> distinct;
    for (std::size_t r : family.rows) {
      const AccuracySettings& s = table.rows[r].settings;
      const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](std::size_t d) {
        const AccuracySettings& o = table.rows[d].settings;
        return o.integrator == s.integrator && o.contact_steps == s.contact_steps &&
               o.capped == s.capped && o.overrides == s.overrides;
      });
      if (!seen) distinct.push_back(r);
    }
    if (distinct.size() < family.rows.size())
      table.notes.push_back(
          fmt::format("{}: {} sets capped to the step of another set are shown "
                      "once",
                      family.description, family.rows.size() - distinct.size()));
    family.rows = std::move(distinct);
    std::stable_sort(family.rows.begin(), family.rows.end(), [&](std::size_t a, std::size_t b) {
      const auto &sa = table.rows[a].settings, &sb = table.rows[b].settings;
      if (sa.integrator != sb.integrator)
        return integrator_rank(sa.integrator) < integrator_rank(sb.integrator);
      return carefulness(sa) < carefulness(sb);
    });
    family.reference_row = *std::min_element(
        family.rows.begin(), family.rows.end(), [&](std::size_t a, std::size_t b) {
          return carefulness(table.rows[a].settings) < carefulness(table.rows[b].settings);
        });
    table.rows[family.reference_row].reference = true;
    std::set<std::pair<std::string, double>> steps;
    for (std::size_t r : family.rows)
      steps.insert({table.rows[r].settings.integrator, table.rows[r].settings.contact_steps});
    family.step_sweep = steps.size() > 1;

    const AccuracyRow& ref = table.rows[family.reference_row];
    auto reference_run = [&](std::int64_t seed) -> const AccuracyRun* {
      for (std::size_t i : ref.runs)
        if (runs[i].seed == seed) return &runs[i];
      return nullptr;
    };
    for (std::size_t r : family.rows) {
      AccuracyRow& row = table.rows[r];
      std::vector<double> restitution, energy, trajectory, slope, diff, wall, cpu, steps_taken;
      for (std::size_t i : row.runs) {
        const AccuracyRun& run = runs[i];
        restitution.push_back(result_or_nan(run, "restitution_error_abs_mean"));
        energy.push_back(result_or_nan(run, "energy_drift_max_rel"));
        slope.push_back(result_or_nan(run, "slope_mean_deg"));
        wall.push_back(run.wall_s);
        cpu.push_back(result_or_nan(run, "cpu_s"));
        steps_taken.push_back(result_or_nan(run, "steps_total"));
        const AccuracyRun* ref_run = reference_run(run.seed);
        if (!ref_run) {
          table.notes.push_back(
              fmt::format("run {} (seed {}): the reference set of '{}' has no run of this seed",
                          run.id, run.seed, family.description));
          trajectory.push_back(nan), diff.push_back(nan);
          continue;
        }
        diff.push_back(slope.back() - result_or_nan(*ref_run, "slope_mean_deg"));
        if (run.grains == 0) {
          auto d = trajectory_rms_deviation(run.samples, ref_run->samples);
          if (!d)
            return AnalysisError{fmt::format("run {} against reference run {}: {}", run.id,
                                             ref_run->id, d.error().message)};
          trajectory.push_back(*d);
        }
      }
      row.restitution_error = mean(restitution);
      row.energy_drift = family.kind == AccuracyKind::energy ? mean(energy) : nan;
      row.trajectory_error_m = rms(trajectory);
      row.slope_deg = mean(slope);
      row.slope_seed_sd_deg = sample_sd(slope);
      row.slope_diff_deg = mean(diff);
      row.slope_diff_sem_deg = sample_sd(diff) / std::sqrt(static_cast<double>(diff.size()));
      row.slope_rms_diff_deg = rms(diff);
      row.wall_s = mean(wall);
      row.cpu_s = mean(cpu);
      row.steps = mean(steps_taken);
    }
  }
  return table;
}

void append_table(AccuracyTable& into, std::vector<AccuracyRun>& into_runs, AccuracyTable part,
                  std::vector<AccuracyRun> part_runs, const std::string& label) {
  const std::size_t run_offset = into_runs.size(), row_offset = into.rows.size(),
                    family_offset = into.families.size();
  for (AccuracyRun& run : part_runs) into_runs.push_back(std::move(run));
  for (AccuracyRow& row : part.rows) {
    row.family += family_offset;
    for (std::size_t& i : row.runs) i += run_offset;
    into.rows.push_back(std::move(row));
  }
  for (AccuracyFamily& family : part.families) {
    if (!label.empty()) family.description = label + family.description;
    for (std::size_t& r : family.rows) r += row_offset;
    family.reference_row += row_offset;
    into.families.push_back(std::move(family));
  }
  for (std::string& note : part.notes) into.notes.push_back(label + note);
}

}  // namespace sandpile::analysis::db
