// Fig. 5–8, the finite platform: the heap mass and its irregular fluctuation, the avalanches the
// mass signal misses, the avalanche-size distribution and the waiting times between avalanches,
// fitted by maximum likelihood (Clauset, Shalizi & Newman) next to the paper's log-log line.
#include <cmath>
#include <numeric>
#include <span>

#include <fmt/format.h>

#include "analysis/db/mass_series.hpp"
#include "analysis/db/slope_statistics.hpp"
#include "analysis/power_law_report.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/row_names.hpp"
#include "analysis/waiting_times.hpp"

namespace sandpile::reproduce {
namespace {

constexpr double paper_exponent = -1.4, paper_exponent_half_digit = 0.05;  // section 3.2
constexpr double kg_to_g = 1e3;

// The per-drop columns of one run after its transient.
struct PlatformSeries {
  std::string run;
  std::vector<double> drop, heap_mass_kg, d_slope_deg, d_mass_kg, mass_lost_kg;
  std::vector<std::int64_t> avalanche_size;
  std::size_t first_used = 0;  // index of the first post-transient drop
};

analysis::Result<std::vector<PlatformSeries>> load_series(const ReproduceContext& ctx,
                                                          const std::vector<std::string>& studies,
                                                          std::string& missing) {
  if (!std::filesystem::exists(ctx.database))
    return analysis::AnalysisError{"the database does not exist yet"};
  auto reader = analysis::db::ResultsReader::open(ctx.database);
  if (!reader) return reader.error();
  const StudyRuns selected = done_runs_of(*reader, studies, ctx.run_ids);
  if (selected.runs.empty()) return analysis::AnalysisError{"no done runs of its studies yet"};
  for (const auto& m : selected.missing) missing += (missing.empty() ? "" : ", ") + m;
  std::vector<PlatformSeries> out;
  for (const auto& run : selected.runs) {
    PlatformSeries s;
    s.run = run.id;
    for (auto [column, target] : {std::pair{"drop", &s.drop},
                                  {"heap_mass_kg", &s.heap_mass_kg},
                                  {"d_slope_deg", &s.d_slope_deg},
                                  {"d_mass_kg", &s.d_mass_kg},
                                  {"mass_lost_kg", &s.mass_lost_kg}}) {
      auto values = reader->real_column(run.id, column);
      if (!values) return values.error();
      *target = std::move(*values);
    }
    auto sizes = reader->integer_column(run.id, "avalanche_size");
    if (!sizes) return sizes.error();
    s.avalanche_size = std::move(*sizes);
    s.first_used = static_cast<std::size_t>(
        std::floor(transient_fraction * static_cast<double>(s.drop.size())));
    out.push_back(std::move(s));
  }
  return out;
}

template <class T>
std::span<const T> after_transient(const std::vector<T>& v, const PlatformSeries& s) {
  return std::span<const T>(v).subspan(std::min(s.first_used, v.size()));
}

analysis::PlotSpec series_plot(const std::vector<PlatformSeries>& runs, const std::string& title,
                               const std::string& y_label,
                               std::vector<double> PlatformSeries::*column, double scale,
                               bool as_points) {
  analysis::PlotSpec spec;
  spec.title = title;
  spec.x_label = "drop events";
  spec.y_label = y_label;
  for (const auto& r : runs) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < r.drop.size(); ++i)
      if (std::isfinite((r.*column)[i]))
        x.push_back(r.drop[i]), y.push_back(scale * (r.*column)[i]);
    const std::string name = fmt::format("run {}", r.run.substr(0, 8));
    if (as_points)
      spec.points.push_back({name, x, y, {}});
    else
      spec.lines.push_back({name, x, y, {}, {}});
  }
  return spec;
}

double mean_of(std::span<const std::int64_t> v) {
  return v.empty() ? std::nan("")
                   : static_cast<double>(std::accumulate(v.begin(), v.end(), std::int64_t{0})) /
                         static_cast<double>(v.size());
}

template <class T>
double coefficient_of_variation(const std::vector<T>& v) {
  if (v.size() < 2) return std::nan("");
  double m = 0;
  for (auto x : v) m += static_cast<double>(x);
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (auto x : v) ss += (static_cast<double>(x) - m) * (static_cast<double>(x) - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1)) / m;
}

}  // namespace

FigureSection reproduce_fig5_6(const ReproduceContext& ctx,
                               const std::vector<std::string>& studies) {
  const std::string heading = "Fig. 5 and 6: mass on a finite platform, slope and mass changes";
  std::string missing;
  auto runs = load_series(ctx, studies, missing);
  if (!runs) return missing_section(FigureId::fig5_6, heading, runs.error().message);
  FigureSection section{FigureId::fig5_6, heading, "", {}};
  std::vector<analysis::db::SeriesSlope> masses;
  std::vector<std::int64_t> intervals;
  std::vector<double> losses;  // mass lost by each drop that loses any, kg
  analysis::db::MissedAvalanches missed;
  double sd_sum = 0;
  for (const auto& r : *runs) {
    masses.push_back(
        analysis::db::analyse_slope_series(r.drop, r.heap_mass_kg, transient_fraction));
    const auto m = after_transient(r.heap_mass_kg, r);
    double ss = 0;
    for (double x : m) ss += (x - masses.back().mean) * (x - masses.back().mean);
    sd_sum += m.size() > 1 ? std::sqrt(ss / static_cast<double>(m.size() - 1)) : std::nan("");
    std::vector<double> lost(after_transient(r.mass_lost_kg, r).begin(),
                             after_transient(r.mass_lost_kg, r).end());
    const auto w = analysis::waiting_times(std::span<const double>(lost), 1e-12);
    for (double x : lost)
      if (x > 0) losses.push_back(x);
    intervals.insert(intervals.end(), w.begin(), w.end());
    const auto counted = analysis::db::count_missed_avalanches(
        after_transient(r.avalanche_size, r), after_transient(r.mass_lost_kg, r), 1);
    missed.avalanches += counted.avalanches, missed.missed += counted.missed;
  }
  const auto mass = analysis::db::combine_seeds(masses);
  const double mass_error = ensemble_error(mass);
  const double relative_sd = sd_sum / static_cast<double>(runs->size()) / mass.mean;
  const double cv = coefficient_of_variation(intervals);
  const double amount_cv = coefficient_of_variation(losses);
  section.rows.push_back(
      {"heap mass on the finite platform (Fig. 5)", "fluctuates irregularly",
       fmt::format("{} g, fluctuation sd {:.1f} % of it; {} drops lose mass, every {:.2f} drops "
                   "(CV {:.2f}), {:.3f} g each (CV {:.2f})",
                   value_pm(kg_to_g * mass.mean, kg_to_g * mass_error, 3, ""), 100 * relative_sd,
                   losses.size(), mean_of(intervals), cv,
                   losses.empty() ? std::nan("")
                                  : kg_to_g * std::accumulate(losses.begin(), losses.end(), 0.0) /
                                        static_cast<double>(losses.size()),
                   amount_cv),
       irregular_losses(cv, amount_cv, static_cast<int>(losses.size())),
       fmt::format("criterion: irregular times or amounts, CV ≥ {} (regular 0, Poisson 1)",
                   irregular_cv)});
  section.rows.push_back(
      {"avalanches that leave the mass unchanged (Fig. 6)", "many small ones",
       fmt::format("{} of {} avalanches (N_A ≥ 1), {:.0f} %", missed.missed, missed.avalanches,
                   100 * missed.fraction()),
       majority(static_cast<int>(missed.missed), static_cast<int>(missed.avalanches)),
       fmt::format("criterion: the 95 % interval of the share above one half "
                   "(Wilson), at least {} avalanches",
                   min_majority_total)});
  section.body = fmt::format(
      "After the first {:.0f} % of each run (the heap filling the platform), {} run(s). The heap "
      "mass is the mass resting on the platform; a drop loses mass when grains leave its "
      "ends.{}\n\n",
      100 * transient_fraction, runs->size(),
      missing.empty() ? "" : fmt::format(" Studies without done runs: {}.", missing));
  section.body +=
      ctx.plot(series_plot(*runs, "Heap mass on the finite platform (Fig. 5)", "heap mass [g]",
                           &PlatformSeries::heap_mass_kg, kg_to_g, false),
               "fig5-mass", "Fig. 5: heap mass against drop events") +
      "\n\n";
  section.body +=
      ctx.plot(series_plot(*runs, "Change of slope per drop (Fig. 6a)", "slope change [deg]",
                           &PlatformSeries::d_slope_deg, 1.0, true),
               "fig6a-slope-change", "Fig. 6a: slope change per drop") +
      "\n\n";
  section.body +=
      ctx.plot(series_plot(*runs, "Change of heap mass per drop (Fig. 6b)", "mass change [g]",
                           &PlatformSeries::d_mass_kg, kg_to_g, true),
               "fig6b-mass-change", "Fig. 6b: mass change per drop") +
      "\n";
  return section;
}

namespace {

analysis::Result<analysis::PowerLawAnalysis> fit(const ReproduceContext& ctx,
                                                 const std::vector<std::int64_t>& values) {
  analysis::PowerLawAnalysisOptions options;
  options.bootstrap = {ctx.bootstrap_replicates, 1, ctx.threads};
  return analysis::analyse_power_law(values, options);
}

std::string fit_text(const analysis::PowerLawAnalysis& a) {
  return fmt::format(
      "α = {:.3f} ± {:.3f} (bootstrap; Fisher ± {:.3f}), x_min = {}, {} of {} values in the tail; "
      "goodness of fit p = {:.2f}; Vuong R vs exponential {:+.2f} (p = {:.2f}), vs log-normal "
      "{:+.2f} (p = {:.2f})",
      a.fit.alpha, a.bootstrap.alpha_sd, a.fit.sigma, a.fit.xmin, a.fit.n_tail, a.fit.n,
      a.goodness_of_fit.p_value, a.alternatives.versus_exponential.normalized_ratio,
      a.alternatives.versus_exponential.p_value, a.alternatives.versus_lognormal.normalized_ratio,
      a.alternatives.versus_lognormal.p_value);
}

}  // namespace

FigureSection reproduce_fig7(const ReproduceContext& ctx, const std::vector<std::string>& studies) {
  const std::string heading = "Fig. 7: avalanche-size distribution";
  std::string missing;
  auto runs = load_series(ctx, studies, missing);
  if (!runs) return missing_section(FigureId::fig7, heading, runs.error().message);
  std::vector<std::int64_t> sizes;
  std::vector<std::string> ids;
  for (const auto& r : *runs) {
    const auto s = after_transient(r.avalanche_size, r);
    sizes.insert(sizes.end(), s.begin(), s.end());
    ids.push_back(r.run);
  }
  auto a = fit(ctx, sizes);
  if (!a)
    return missing_section(
        FigureId::fig7, heading,
        fmt::format("the fit failed on {} avalanche sizes: {}", sizes.size(), a.error().message));
  FigureSection section{FigureId::fig7, heading, "", {}};
  const double sd = std::isfinite(a->bootstrap.alpha_sd) ? a->bootstrap.alpha_sd : a->fit.sigma;
  section.rows.push_back(
      {std::string(row_name::size_exponent), "≈ −1.4",
       fmt::format("{} (x_min = {}, {} avalanches in the tail)", value_pm(-a->fit.alpha, sd, 3),
                   a->fit.xmin, a->fit.n_tail),
       static_cast<int>(a->fit.n_tail) < min_tail
           ? Verdict::undetermined
           : compare_value(-a->fit.alpha, sd, paper_exponent, paper_exponent_half_digit),
       fmt::format("at least {} avalanches in the tail to decide; experiments: −2.5 (Held et "
                   "al.), −2.134 (Bretz et al.)",
                   min_tail)});
  section.rows.push_back(
      {std::string(row_name::size_exponent_log_log), "≈ −1.4",
       a->log_log.ok
           ? fmt::format("{} ({} bins)", value_pm(a->log_log.slope, a->log_log.slope_error, 3),
                         a->log_log.bins_used)
           : "n/a (fewer than 3 bins)",
       a->log_log.ok ? compare_value(a->log_log.slope, a->log_log.slope_error, paper_exponent,
                                     paper_exponent_half_digit)
                     : Verdict::undetermined,
       "biased; shown because the paper used it"});
  section.rows.push_back(
      {std::string(row_name::sizes_power_law), "\"might follow a power law\"",
       fmt::format("goodness of fit p = {:.2f} ({} synthetic sets)", a->goodness_of_fit.p_value,
                   a->goodness_of_fit.replicates),
       power_law_not_rejected(a->goodness_of_fit.p_value, static_cast<int>(a->fit.n_tail)),
       fmt::format("criterion: not rejected, p ≥ {} (CSN), with at least {} values in the tail",
                   power_law_p_threshold, min_tail)});
  section.body = fmt::format(
      "Avalanche size N_A (grains other than the dropped one displaced by more than the "
      "threshold) of every drop after the first {:.0f} % of each of {} run(s): {} drops, pooled. "
      "Discrete power-law maximum-likelihood fit with x_min chosen by the KS distance, {} "
      "bootstrap replicates (seed 1).\n\n{}\n\n",
      100 * transient_fraction, runs->size(), sizes.size(), ctx.bootstrap_replicates, fit_text(*a));
  section.body +=
      ctx.plot(analysis::power_law_plot(*a, "avalanche size N_A",
                                        analysis::db::describe_source(ctx.database, ids) +
                                            "; discrete MLE after Clauset, Shalizi & Newman 2009"),
               "fig7-avalanche-sizes", "Fig. 7: avalanche-size distribution") +
      "\n";
  return section;
}

FigureSection reproduce_fig8(const ReproduceContext& ctx, const std::vector<std::string>& studies) {
  const std::string heading = "Fig. 8: waiting times between avalanches";
  std::string missing;
  auto runs = load_series(ctx, studies, missing);
  if (!runs) return missing_section(FigureId::fig8, heading, runs.error().message);
  std::vector<std::int64_t> waits;
  std::vector<std::string> ids;
  for (const auto& r : *runs) {
    const auto w = analysis::waiting_times(after_transient(r.avalanche_size, r), 1);
    waits.insert(waits.end(), w.begin(), w.end());
    ids.push_back(r.run);
  }
  auto a = fit(ctx, waits);
  if (!a)
    return missing_section(
        FigureId::fig8, heading,
        fmt::format("the fit failed on {} waiting times: {}", waits.size(), a.error().message));
  const auto& alt = a->alternatives;
  FigureSection section{FigureId::fig8, heading, "", {}};
  section.rows.push_back(
      {"waiting times between avalanches (N_A ≥ 1)", "not clearly a power law", fit_text(*a),
       not_clearly_power_law(a->goodness_of_fit.p_value, alt.versus_exponential.normalized_ratio,
                             alt.versus_exponential.p_value, alt.versus_lognormal.normalized_ratio,
                             alt.versus_lognormal.p_value, static_cast<int>(a->fit.n_tail)),
       fmt::format("criterion: clearly a power law, not reproduced, only if not rejected (p ≥ 0.1) "
                   "and preferred to both rivals (Vuong p < 0.1); rejected, or beaten by a rival, "
                   "or not singled out by a tail of at least {} values: reproduced",
                   min_tail)});
  section.body = fmt::format(
      "Waiting time: drops from one avalanche (N_A ≥ 1) to the next, within each run, after the "
      "first {:.0f} % of each of {} run(s): {} waiting times, pooled.\n\n{}\n\n",
      100 * transient_fraction, runs->size(), waits.size(), fit_text(*a));
  section.body +=
      ctx.plot(analysis::power_law_plot(*a, "waiting time [drops]",
                                        analysis::db::describe_source(ctx.database, ids) +
                                            "; discrete MLE after Clauset, Shalizi & Newman 2009"),
               "fig8-waiting-times", "Fig. 8: waiting times between avalanches") +
      "\n";
  return section;
}

}  // namespace sandpile::reproduce
