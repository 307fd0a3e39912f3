// `sandpile analyze sleeping RESULTS.sqlite [--reference OTHER.sqlite]`: piles grown with
// sleeping against the same piles without it (issue 6). Each set with sleeping is compared with
// the set without sleeping that shares all its other parameters, pile by pile and over seeds,
// and the table says which observables agree within the seed-to-seed spread.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/db/sleeping_comparison.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::db {
namespace {

constexpr double agreement_level = 0.05;  // p below this: the difference exceeds the spread

struct SleepingOptions {
  DatabaseOptions db;
  std::string reference;
  std::string reference_study;
  double transient = 0.5;
  std::int64_t tail = 0;
};

using store::Json;

Json difference_json(const std::optional<MeanDifference>& d) {
  if (!d) return nullptr;
  return {
      {"difference", d->difference}, {"error", d->error}, {"dof", d->dof}, {"p_value", d->p_value}};
}

Json set_json(const PileSet& set, std::size_t k) {
  Json piles = Json::array();
  for (const auto& p : set.piles)
    piles.push_back({{"id", p.run.id},
                     {"seed", p.run.seed},
                     {"drops", p.drops},
                     {"phi_deg", p.phi_deg},
                     {"phi_fit_deg", p.phi_fit_deg},
                     {"mean_avalanche_size", p.mean_size},
                     {"largest_avalanche", p.largest},
                     {"tail_drops", p.tail},
                     {"unsettled_drops", p.unsettled},
                     {"wall_s", p.wall_s}});
  return {{"set", k},
          {"params", Json::parse(set.first().group_json)},
          {"sleeping", set.sleeping},
          {"tail_size", set.tail_size},
          {"piles", piles}};
}

Json result_json(const SleepingComparison& c) {
  Json sets = Json::array(), comparisons = Json::array();
  for (std::size_t k = 0; k < c.sets.size(); ++k) sets.push_back(set_json(c.sets[k], k));
  for (const auto& s : c.comparisons)
    comparisons.push_back({{"set", s.set},
                           {"reference", s.reference},
                           {"phi_deg", difference_json(s.phi)},
                           {"phi_fit_deg", difference_json(s.phi_fit)},
                           {"mean_avalanche_size", difference_json(s.mean_size)},
                           {"tail_p_value", s.tail_p_value},
                           {"ks_statistic", s.sizes.statistic},
                           {"ks_p_value", s.sizes.p_value},
                           {"speed_up", s.speed_up}});
  return {
      {"transient_fraction", c.transient_fraction}, {"sets", sets}, {"comparisons", comparisons}};
}

void print_set(std::FILE* out, const PileSet& set, std::size_t k) {
  const RunRow& first = set.first();
  fmt::print(out, "\nset {}: {}, {} L/r = {:g}, {} grains, {} piles\n  {}\n", k,
             set.sleeping ? "sleeping" : "no sleeping", first.model, first.l_over_r, first.grains,
             set.piles.size(), first.group_json);
  fmt::print(out, "  {:<12} {:>5} {:>6} {:>8} {:>8} {:>9} {:>8} {:>8} {:>10} {:>10}\n", "run",
             "seed", "drops", "Φ [deg]", "Φ fit", "mean N_A", "largest",
             fmt::format("N_A≥{}", set.tail_size), "unsettled", "wall [s]");
  for (const auto& p : set.piles)
    fmt::print(out,
               "  {:<12} {:>5} {:>6} {:>8.2f} {:>8.2f} {:>9.2f} {:>8} {:>8} {:>10} {:>10.0f}\n",
               p.run.id.substr(0, 12), p.run.seed, p.drops, p.phi_deg, p.phi_fit_deg, p.mean_size,
               p.largest, p.tail, p.unsettled, p.wall_s);
}

const char* verdict(double p_value) {
  return p_value < agreement_level ? "differs" : "agrees";
}

std::string agreement(const std::optional<MeanDifference>& d) {
  return d ? verdict(d->p_value) : "needs two piles a side, each with a finite mean";
}

void print_difference(std::FILE* out, std::string_view what, const std::optional<MeanDifference>& d,
                      std::string_view unit) {
  if (!d) {
    fmt::print(out, "  {:<12} -  ({})\n", what, agreement(d));
    return;
  }
  fmt::print(out, "  {:<12} {:+.2f} ± {:.2f}{}  Welch p = {:.2g} on {:.1f} dof: {}\n", what,
             d->difference, d->error, unit, d->p_value, d->dof, agreement(d));
}

void print_comparison(std::FILE* out, const SleepingComparison& c, const SetComparison& s) {
  const PileSet& set = c.sets[s.set];
  const PileSet& ref = c.sets[s.reference];
  fmt::print(out, "\nset {} (sleeping) against set {} (no sleeping), over seeds:\n", s.set,
             s.reference);
  print_difference(out, "Φ", s.phi, "°");
  print_difference(out, "Φ fit", s.phi_fit, "°");
  print_difference(out, "mean N_A", s.mean_size, "");
  const auto share = [](const PileSet& p) {
    return 100.0 * double(p.total(&PileSummary::tail)) / double(p.drops());
  };
  fmt::print(out,
             "  N_A ≥ {:<5} {} of {} drops ({:.1f} %) against {} of {} ({:.1f} %), exact p = "
             "{:.2g}: {}\n",
             set.tail_size, set.total(&PileSummary::tail), set.drops(), share(set),
             ref.total(&PileSummary::tail), ref.drops(), share(ref), s.tail_p_value,
             verdict(s.tail_p_value));
  fmt::print(out,
             "  N_A sizes    KS D = {:.3f}, p = {:.2g} over the pooled drops (ties make it "
             "conservative): {}\n",
             s.sizes.statistic, s.sizes.p_value, verdict(s.sizes.p_value));
  fmt::print(out, "  unsettled    {} of {} drops against {} of {}\n",
             set.total(&PileSummary::unsettled), set.drops(), ref.total(&PileSummary::unsettled),
             ref.drops());
  fmt::print(out,
             "  wall time    {:.1f}× faster per pile (as comparable as the loads the runs had)\n",
             s.speed_up);
}

PlotSpec size_plot(const SleepingComparison& c, const std::string& caption) {
  PlotSpec spec;
  spec.title = "Avalanche sizes with and without sleeping";
  spec.x_label = "avalanche size N_A";
  spec.y_label = "fraction of drops with N_A ≥ x";
  spec.caption = caption;
  spec.log_x = spec.log_y = true;
  for (std::size_t k = 0; k < c.sets.size(); ++k) {
    std::vector<std::int64_t> sizes;
    for (const auto& p : c.sets[k].piles) sizes.insert(sizes.end(), p.sizes.begin(), p.sizes.end());
    std::sort(sizes.begin(), sizes.end());
    PointSeries points;
    points.title = fmt::format("set {} ({})", k, c.sets[k].sleeping ? "sleeping" : "no sleeping");
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      if (sizes[i] < 1 || (i > 0 && sizes[i] == sizes[i - 1])) continue;
      points.x.push_back(double(sizes[i]));
      points.y.push_back(double(sizes.size() - i) / double(sizes.size()));
    }
    spec.points.push_back(std::move(points));
  }
  return spec;
}

void run(const SleepingOptions& o, const AnalyzeIo& io) {
  Selection selection = open_selection(o.db, io, "sleeping");
  std::vector<SourceRuns> sources{{&selection.reader, selection.runs}};
  std::optional<Selection> reference;
  if (!o.reference.empty()) {
    DatabaseOptions ref = o.db;
    ref.database = o.reference, ref.study = o.reference_study, ref.runs.clear();
    reference.emplace(open_selection(ref, io, "sleeping"));
    sources.push_back({&reference->reader, reference->runs});
  }
  auto comparison = compare_sleeping(sources, o.transient, o.tail);
  if (!comparison) cli::fail(io, "sleeping", comparison.error());
  std::vector<std::string> reference_ids =
      reference ? reference->run_ids() : std::vector<std::string>{};
  const Json options = {
      {"transient", o.transient}, {"tail", o.tail}, {"reference_runs", reference_ids}};
  const AnalysisIdentity identity{"sleeping", store::dump_json(options), selection.run_ids()};
  if (!o.db.json) {
    fmt::print(io.out,
               "Sleeping against no sleeping: {}{}; Φ over the last {:.0f} % of the drops\n",
               o.db.database, o.reference.empty() ? "" : fmt::format(" and {}", o.reference),
               100 * (1 - o.transient));
    for (std::size_t k = 0; k < comparison->sets.size(); ++k)
      print_set(io.out, comparison->sets[k], k);
    for (const auto& s : comparison->comparisons) print_comparison(io.out, *comparison, s);
  }
  store_and_report(o.db, io, identity, result_json(*comparison));
  if (!o.db.no_plot)
    write_plot_or_fail(size_plot(*comparison, describe_source(o.db.database, identity.run_ids)),
                       plot_prefix(o.db, "sleeping"), io, "sleeping", o.db.json);
}

}  // namespace

void register_sleeping_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<SleepingOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "sleeping",
      "Piles grown with sleeping against the same piles without: Φ, avalanche sizes, "
      "cost, within the seed-to-seed spread");
  add_database_options(*sub, options->db);
  auto* reference = sub->add_option(
      "--reference", options->reference,
      "Another result database whose done runs without sleeping may serve as references");
  reference->check(CLI::ExistingFile);
  sub->add_option("--reference-study", options->reference_study,
                  "Only the done runs of this study in --reference")
      ->needs(reference);
  sub->add_option("--transient", options->transient,
                  "Fraction of each pile's drops left out before the mean Φ")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999));
  sandpile::cli::default_in_words(
      sub->add_option("--tail", options->tail,
                      "Smallest N_A counted as a large avalanche (default: a tenth of the grains)"))
      ->check(sandpile::cli::integer_at_least(1));
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
