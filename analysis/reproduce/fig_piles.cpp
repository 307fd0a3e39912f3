// Fig. 2 (snapshots of piles of composite and round grains) and Fig. 3 (the slope against the
// number of grains dropped): whether Φ of composite grains is the same at both sizes and
// independent of N, and whether the slope of round grains falls as the pile grows.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>

#include <fmt/format.h>

#include "analysis/db/slope_ensemble.hpp"
#include "analysis/few_seeds.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/pile_size_effect.hpp"
#include "analysis/reproduce/row_names.hpp"
#include "analysis/seeds_to_decide.hpp"
#include "engine/render/pile_picture.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::reproduce {
namespace {

using analysis::db::EnsembleSlope;
using analysis::db::SeriesSlope;

constexpr double paper_slope_deg = 21.0, paper_slope_half_digit = 0.5;  // "Φ ≈ 21°", section 3.1

bool is_round(const std::string& model) {
  return model == "disk";
}

}  // namespace

FigureSection reproduce_fig2(const ReproduceContext& ctx, const std::vector<std::string>& studies) {
  const std::string heading = "Fig. 2: snapshots of piles";
  const PileSizes sizes = pile_sizes(ctx.variant);
  if (!std::filesystem::exists(ctx.database))
    return missing_section(FigureId::fig2, heading, "the database does not exist yet");
  store::SqliteDb db = store::open_store_read_only(ctx.database);
  std::string body =
      "Stored pile states (the study's `snapshots`), drawn to scale by the cairo renderer with the "
      "measured slope lines. Each picture is a state of the first seed's run of Fig. 3, so the "
      "smaller pile is the larger one earlier in its growth, as dropping grains one at a time "
      "makes it.\n\n| picture | grains | model | run | Φ at this drop [deg] "
      "|\n|---|---|---|---|---|\n";
  std::string images;
  int drawn = 0;
  for (const auto& study : studies) {
    auto q = db.prepare(
        "SELECT s.run_id, s.\"drop\", s.state, r.model, d.slope_deg FROM snapshots s "
        "JOIN study_runs sr ON sr.run_id = s.run_id JOIN runs r ON r.id = s.run_id "
        "LEFT JOIN drops d ON d.run_id = s.run_id AND d.\"drop\" = s.\"drop\" "
        "WHERE sr.study = ?1 AND r.status = 'done' ORDER BY r.model, s.\"drop\", s.run_id");
    q.bind_all(std::string_view(study));
    while (q.step()) {
      const std::string run = q.column_text(0), model = q.column_text(3);
      if (!ctx.run_ids.contains(run)) continue;  // another model version
      const auto drop = q.column_int(1);
      const bool round = is_round(model);
      const bool wanted = round ? (drop == sizes.round_small || drop == sizes.round_large)
                                : (drop == sizes.composite_small || drop == sizes.composite_large);
      if (!wanted) continue;
      const char letter = static_cast<char>('a' + drawn);
      const std::string what = round ? "round grains with friction" : "composite grains, L/r = 4";
      render::PictureOptions picture;
      picture.width_px = 800;
      picture.title = fmt::format("Fig. 2{}: {} {}", letter, drop, what);
      const std::string name =
          fmt::format("fig2{}-{}-N{}.png", letter, round ? "round" : "composite", drop);
      std::filesystem::create_directories(ctx.figures_dir);
      const PileSnapshot pile = store::decode_snapshot(q.column_blob(2));
      if (const auto error = render::write_pile_picture(pile, ctx.figures_dir / name, picture)) {
        images += fmt::format("*(picture {} not drawn: {})*\n\n", name, error->message);
      } else {
        images += fmt::format("![Fig. 2{}: {} {}]({})\n\n", letter, drop, what,
                              ctx.link(ctx.figures_dir / name));
      }
      body += fmt::format("| 2{} | {} | {} | `{}` | {:.2f} |\n", letter, drop, what,
                          run.substr(0, 12), q.column_double(4));
      ++drawn;
    }
  }
  if (drawn == 0)
    return missing_section(FigureId::fig2, heading,
                           "no snapshots of done runs at the Fig. 2 sizes in the database");
  return {FigureId::fig2, heading, body + "\n" + images, {}};
}

namespace {

// Φ up to drop n of every run of a set, after the same transient share: the slope of the pile
// when it had n grains, with seeds as the ensemble.
EnsembleSlope slope_at(const analysis::db::SlopeEnsembles& e, const analysis::db::ParameterSet& set,
                       int n, std::size_t estimator) {
  std::vector<SeriesSlope> runs;
  for (std::size_t m : set.members) {
    const auto& r = e.runs[m];
    const auto count = std::min<std::size_t>(static_cast<std::size_t>(n), r.drop.size());
    if (count < static_cast<std::size_t>(n)) continue;  // the run never reached n grains
    runs.push_back(analysis::db::analyse_slope_series(std::span(r.drop).first(count),
                                                      std::span(r.phi_deg[estimator]).first(count),
                                                      transient_fraction));
  }
  return analysis::db::combine_seeds(runs);
}

// Each run's Φ up to drop n by seed, for the paired differences: the piles of one seed at two
// sizes are one pile at two moments of its growth, so their pile-to-pile spread cancels.
std::map<std::int64_t, double> run_means_at(const analysis::db::SlopeEnsembles& e,
                                            const analysis::db::ParameterSet& set, int n) {
  std::map<std::int64_t, double> by_seed;
  for (std::size_t m : set.members) {
    const auto& r = e.runs[m];
    if (r.drop.size() < static_cast<std::size_t>(n)) continue;
    const auto count = static_cast<std::size_t>(n);
    const double mean =
        analysis::db::analyse_slope_series(std::span(r.drop).first(count),
                                           std::span(r.phi_deg[0]).first(count), transient_fraction)
            .mean;
    if (std::isfinite(mean)) by_seed[r.run.seed] = mean;
  }
  return by_seed;
}

// Φ(small) − Φ(large) over the seeds that reached both sizes; none with fewer than two.
std::optional<analysis::PairedDifference> paired_sizes(
    const std::map<std::int64_t, double>& small, const std::map<std::int64_t, double>& large) {
  std::vector<double> a, b;
  for (const auto& [seed, phi] : small)
    if (const auto it = large.find(seed); it != large.end())
      a.push_back(phi), b.push_back(it->second);
  if (a.size() < 2) return std::nullopt;
  return analysis::paired_difference(a, b);
}

std::vector<double> values_of(const std::map<std::int64_t, double>& by_seed) {
  std::vector<double> v;
  for (const auto& [seed, phi] : by_seed) v.push_back(phi);
  return v;
}

// The paper's Φ is one run: beside our mean, the interval one pile of ours falls in.
std::string single_pile_text(const std::map<std::int64_t, double>& by_seed) {
  if (by_seed.size() < 2) return "";
  const auto s = analysis::sample_of(values_of(by_seed));
  const bool inside =
      s.prediction95.low <= paper_slope_deg && paper_slope_deg <= s.prediction95.high;
  return fmt::format(
      "; one pile: 95 % prediction {} (sd {:.2f}° over {} piles), the paper's one "
      "run {} it",
      interval_text(s.prediction95, 1), s.sd, s.n, inside ? "inside" : "outside");
}

// A mean of k seeds enters the 2σ rule with its Student-t width.
double seeds_sigma(double error, std::size_t runs) {
  return runs >= 2 ? analysis::t_scaled_sigma(error, static_cast<double>(runs - 1)) : error;
}

std::vector<analysis::db::RunRow> runs_of(const analysis::db::SlopeEnsembles& e,
                                          const analysis::db::ParameterSet& set) {
  std::vector<analysis::db::RunRow> runs;
  for (std::size_t m : set.members) runs.push_back(e.runs[m].run);
  return runs;
}

std::string paired_text(const std::optional<analysis::PairedDifference>& d) {
  if (!d) return "n/a (fewer than two piles at both sizes)";
  return fmt::format("{}, 95 % {} (paired over {} piles, t on {:.0f} dof)",
                     value_pm(d->mean, d->error, 2, "°"), interval_text(d->ci95, 2), d->pairs,
                     d->dof);
}

// Φ against N averaged over the seeds of a set, drop by drop, with a band of ± the standard
// error over seeds: one line per model, however many seeds.
analysis::LineSeries mean_over_seeds(const analysis::db::SlopeEnsembles& e,
                                     const analysis::db::ParameterSet& set,
                                     const std::string& model) {
  analysis::LineSeries line;
  line.title = set.members.size() > 1
                   ? fmt::format("{}, mean of {} seeds ± s.e.", model, set.members.size())
                   : model;
  std::size_t longest = 0;
  for (std::size_t m : set.members) longest = std::max(longest, e.runs[m].drop.size());
  for (std::size_t d = 0; d < longest; ++d) {
    double sum = 0, sum2 = 0, n = 0, drop = 0;
    for (std::size_t m : set.members) {
      const auto& r = e.runs[m];
      if (d >= r.drop.size() || !std::isfinite(r.phi_deg[0][d])) continue;
      sum += r.phi_deg[0][d], sum2 += r.phi_deg[0][d] * r.phi_deg[0][d], n += 1, drop = r.drop[d];
    }
    if (n == 0) continue;
    const double mean = sum / n;
    const double se = n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)) / n) : 0;
    line.x.push_back(drop), line.y.push_back(mean);
    line.y_low.push_back(mean - se), line.y_high.push_back(mean + se);
  }
  return line;
}

std::string trend_text(const analysis::db::Trend& t) {
  if (!std::isfinite(t.slope)) return "n/a";
  return fmt::format("{:+.4f} ± {:.4f} deg/grain, 95 % {}", t.slope, t.error,
                     interval_text(t.ci95, 4));
}

// Φ(N): each run's slope when it had N grains (the mean over drops N/2 + 1 … N), averaged over
// the seeds, for every model; its own figure and table, apart from the drop-by-drop lines.
std::string phi_of_n_part(const ReproduceContext& ctx, const analysis::db::SlopeEnsembles& e,
                          const std::string& caption) {
  analysis::PlotSpec spec;
  spec.title = "Slope against pile size (Fig. 3), time average over drops N/2+1 ... N";
  spec.x_label = "grains in the pile N";
  spec.y_label = "slope Phi(N) [deg]";
  spec.caption = caption + "; error bars: larger of s.e. over seeds and within runs";
  double largest = 0;
  std::string table =
      "| model | N | seeds | Φ(N) Eq. 13 [deg] | Φ(N) line fit [deg] |\n"
      "|---|---|---|---|---|\n";
  for (const auto& set : e.sets) {
    const auto& first = e.first_run(set);
    const std::string model = is_round(first.model) ? "round grains" : "composite grains";
    analysis::PointSeries series{model, {}, {}, {}};
    for (int n : phi_of_n_sizes(static_cast<int>(first.grains))) {
      const EnsembleSlope at = slope_at(e, set, n, 0), fit = slope_at(e, set, n, 1);
      if (at.runs == 0 || !std::isfinite(at.mean)) continue;
      table += fmt::format("| {} | {} | {} | {} | {} |\n", model, n, at.runs,
                           value_pm(at.mean, ensemble_error(at), 2),
                           value_pm(fit.mean, ensemble_error(fit), 2));
      const double error = ensemble_error(at);
      series.x.push_back(n), series.y.push_back(at.mean);
      series.y_error.push_back(std::isfinite(error) ? error : 0.0);
    }
    if (!series.x.empty()) largest = std::max(largest, series.x.back());
    spec.points.push_back(std::move(series));
  }
  if (largest > 0) spec.x_range = std::pair{0.0, 1.05 * largest};  // the last point not on the edge
  return "### Φ(N): the slope at each pile size\n\nEach run's Φ when it held N grains, the mean "
         "of Eq. 11–13 over drops N/2 + 1 … N, averaged over its seeds.\n\n" +
         table + "\n" + ctx.plot(spec, "fig3b-slope-at-n", "Fig. 3b: slope against pile size") +
         "\n";
}

}  // namespace

FigureSection reproduce_fig3(const ReproduceContext& ctx, const std::vector<std::string>& studies) {
  const std::string heading = "Fig. 3: slope against the number of grains";
  if (!std::filesystem::exists(ctx.database))
    return missing_section(FigureId::fig3, heading, "the database does not exist yet");
  auto reader = analysis::db::ResultsReader::open(ctx.database);
  if (!reader) return missing_section(FigureId::fig3, heading, reader.error().message);
  const StudyRuns selected = done_runs_of(*reader, studies, ctx.run_ids);
  if (selected.runs.empty())
    return missing_section(FigureId::fig3, heading, "no done runs of its studies yet");
  auto e = analysis::db::load_slope_ensembles(*reader, selected.runs, transient_fraction);
  if (!e) return missing_section(FigureId::fig3, heading, e.error().message);
  const PileSizes sizes = pile_sizes(ctx.variant);
  const SizeEffect size_effect =
      pile_size_effect(ctx, selected.runs, sizes.composite_small, sizes.composite_large);

  FigureSection section{FigureId::fig3, heading, "", {}};
  std::string& body = section.body;
  body = fmt::format(
      "Φ by Eq. 11–13 (`slope_deg`) and by a straight-line fit of the flank (`slope_fit_deg`), "
      "after leaving out the first {:.0f} % of each run's drops. Errors are the larger of the "
      "standard error over seeds and the within-run one (blocking); dΦ/dN is the least-squares "
      "trend over the "
      "same drops with its 95 % interval (t over seeds).\n\n"
      "| model | N | seeds | Φ Eq. 13 [deg] | Φ line fit [deg] | dΦ/dN (Eq. 13) |\n"
      "|---|---|---|---|---|---|\n",
      100 * transient_fraction);
  analysis::PlotSpec spec;
  spec.title = "Slope against grains dropped (Fig. 3), Eq. 11-13";
  spec.x_label = "grains dropped N";
  spec.y_label = "slope Φ [deg]";
  spec.caption = analysis::db::describe_source(ctx.database, [&] {
    std::vector<std::string> ids;
    for (const auto& r : selected.runs) ids.push_back(r.id);
    return ids;
  }());
  for (std::size_t k = 0; k < e->sets.size(); ++k) {
    const auto& set = e->sets[k];
    const auto& first = e->first_run(set);
    const bool round = is_round(first.model);
    const std::string model = round ? "round grains" : "composite grains";
    spec.lines.push_back(mean_over_seeds(*e, set, model));
    const EnsembleSlope& eq13 = set.stats[0];
    const EnsembleSlope& fit = set.stats[1];
    body += fmt::format("| {} | {} | {} | {} | {} | {} |\n", model, first.grains, eq13.runs,
                        value_pm(eq13.mean, ensemble_error(eq13), 2),
                        value_pm(fit.mean, ensemble_error(fit), 2), trend_text(eq13.trend));
    const int small = round ? sizes.round_small : sizes.composite_small;
    const EnsembleSlope at_small = slope_at(*e, set, small, 0);
    const EnsembleSlope fit_small = slope_at(*e, set, small, 1);
    const double small_error = ensemble_error(at_small), large_error = ensemble_error(eq13);
    const auto small_by_seed = run_means_at(*e, set, small);
    const auto large_by_seed = run_means_at(*e, set, static_cast<int>(first.grains));
    const auto difference = paired_sizes(small_by_seed, large_by_seed);
    const std::string integrator = integrator_of(ctx.database, runs_of(*e, set));
    // A trend that changes Φ by less than the paper's resolution over the sizes it compared is
    // no trend it could have seen: the margin of the trend tests, per grain.
    const double span = static_cast<double>(first.grains - small);
    const double per_grain_margin = span > 0 ? slope_resolution_deg / span : std::nan("");
    const std::string margin_text =
        fmt::format("{:.2g}°/grain: {}° over N = {} … {}", per_grain_margin, slope_resolution_deg,
                    small, first.grains);
    // The trend over seeds is a one-sample t on the runs' trends.
    const double trend_sd = eq13.trend.error * std::sqrt(static_cast<double>(eq13.runs));
    if (!round) {
      TableRow small_row{
          row_name::composite_slope(small), "≈ 21°",
          value_pm(at_small.mean, small_error, 2, "°") + single_pile_text(small_by_seed),
          compare_value(at_small.mean, seeds_sigma(small_error, at_small.runs), paper_slope_deg,
                        paper_slope_half_digit),
          fmt::format("mean over drops {}–{}, {} seed(s); σ with t({}) for the 2σ rule",
                      small / 2 + 1, small, at_small.runs, at_small.runs - 1)};
      small_row.integrator = integrator;
      section.rows.push_back(small_row);
      TableRow large_row{
          row_name::composite_slope(static_cast<int>(first.grains)), "≈ 21°",
          value_pm(eq13.mean, large_error, 2, "°") + single_pile_text(large_by_seed),
          compare_value(eq13.mean, seeds_sigma(large_error, eq13.runs), paper_slope_deg,
                        paper_slope_half_digit),
          fmt::format("line fit of the flank: {}; σ with t({}) for the 2σ rule",
                      value_pm(fit.mean, ensemble_error(fit), 2, "°"), eq13.runs - 1)};
      large_row.integrator = integrator;
      section.rows.push_back(large_row);
      // What the stored piles say about why goes with a difference that is there.
      const Verdict same =
          difference ? negligible(difference->ci95, slope_resolution_deg) : Verdict::undetermined;
      const bool explain = same == Verdict::disagree && !size_effect.why.empty();
      TableRow diff_row{
          fmt::format("Φ(N = {}) − Φ(N = {}), composite grains", small, first.grains),
          "0 (≈ 21° at both)", paired_text(difference), same,
          fmt::format("criterion: the 95 % interval within ±{}° reproduces, wholly outside it "
                      "does not; the same piles at two sizes, so paired{}",
                      slope_resolution_deg, explain ? "; " + size_effect.why : "")};
      diff_row.integrator = integrator;
      if (same == Verdict::undetermined && difference)
        diff_row.to_decide = to_decide_text(
            analysis::pairs_to_decide(
                distance_to_decide_negligible(difference->mean, slope_resolution_deg),
                difference->sd),
            difference->pairs, "piles");
      section.rows.push_back(diff_row);
      TableRow trend_row{"dΦ/dN, composite grains", "0 (Φ independent of N)",
                         trend_text(eq13.trend), negligible(eq13.trend.ci95, per_grain_margin),
                         "criterion: the 95 % interval within ±" + margin_text +
                             " reproduces, wholly outside it does not"};
      trend_row.integrator = integrator;
      if (trend_row.verdict == Verdict::undetermined)
        trend_row.to_decide =
            to_decide_text(
                analysis::pairs_to_decide(
                    distance_to_decide_negligible(eq13.trend.slope, per_grain_margin), trend_sd),
                eq13.runs, "seeds") +
            "; the Φ(N) difference above decides the same claim with fewer";
      section.rows.push_back(trend_row);
    } else {
      const Verdict flattens = difference ? exceeds_interval(difference->ci95, slope_resolution_deg)
                                          : Verdict::undetermined;
      TableRow flatten_row{
          row_name::round_flattens(small, static_cast<int>(first.grains)), "decreases as N grows",
          fmt::format("{} → {}; Φ({}) − Φ({}) = {}", value_pm(at_small.mean, small_error, 2, "°"),
                      value_pm(eq13.mean, large_error, 2, "°"), small, first.grains,
                      paired_text(difference)),
          flattens,
          fmt::format("criterion: the 95 % interval of the paired difference above 0 reproduces; "
                      "wholly below {}° does not",
                      slope_resolution_deg)};
      flatten_row.integrator = integrator;
      if (flattens == Verdict::undetermined && difference)
        flatten_row.to_decide = to_decide_text(
            analysis::pairs_to_decide(
                distance_to_decide_exceeds(difference->mean, slope_resolution_deg), difference->sd),
            difference->pairs, "piles");
      section.rows.push_back(flatten_row);
      TableRow trend_row{
          "dΦ/dN, round grains", "< 0", trend_text(eq13.trend),
          decreases(eq13.trend.ci95, per_grain_margin),
          "criterion: the 95 % interval below 0 reproduces; above −" + margin_text + " does not"};
      trend_row.integrator = integrator;
      if (trend_row.verdict == Verdict::undetermined)
        trend_row.to_decide = to_decide_text(
            analysis::pairs_to_decide(std::fabs(eq13.trend.slope), trend_sd), eq13.runs, "seeds");
      section.rows.push_back(trend_row);
    }
    body += fmt::format("| {} | {} | {} | {} | {} | {} |\n", model, small, at_small.runs,
                        value_pm(at_small.mean, ensemble_error(at_small), 2),
                        value_pm(fit_small.mean, ensemble_error(fit_small), 2),
                        trend_text(at_small.trend));
  }
  body += "\n" + ctx.plot(spec, "fig3-slope-vs-n", "Fig. 3: slope against grains dropped") + "\n";
  body += "\n" + phi_of_n_part(ctx, *e, spec.caption);
  body += "\n" + size_effect.markdown;
  return section;
}

}  // namespace sandpile::reproduce
