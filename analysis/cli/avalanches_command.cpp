// `sandpile analyze avalanches`: the power-law analysis of avalanche sizes (Fig. 7) or of the
// waiting times between them (Fig. 8), from a text file (--input) or from the runs of a result
// database (DATABASE [--study|--run] [--measure]); waiting times never span two runs.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/integer_series_file.hpp"
#include "analysis/power_law_report.hpp"
#include "analysis/waiting_times.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::cli {
namespace {

struct AvalancheOptions {
  std::string input;
  DatabaseSampleQuery query;  // query.database empty: the data come from --input
  bool no_plot = false;
  bool json = false;
  std::size_t bootstrap = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::string plot_prefix;
  std::optional<std::int64_t> waiting_threshold;
  std::optional<std::int64_t> xmin;
  double bins_per_decade = 5.0;
};

using store::Json;

Json report_fields(const AvalancheOptions& o, const std::string& quantity,
                   const PowerLawAnalysis& a) {
  const auto& f = a.fit;
  const auto& alt = a.alternatives;
  const double no_fit = std::nan("");
  return {
      {"quantity", quantity},
      {"n", f.n},
      {"alpha", f.alpha},
      {"xmin", f.xmin},
      {"sigma", f.sigma},
      {"n_tail", f.n_tail},
      {"ks_distance", f.ks_distance},
      {"xmin_candidates", f.candidates},
      {"gof_p", a.goodness_of_fit.p_value},
      {"gof_replicates", a.goodness_of_fit.replicates},
      {"lr_exponential", alt.versus_exponential.normalized_ratio},
      {"p_exponential", alt.versus_exponential.p_value},
      {"log_ratio_exponential", alt.versus_exponential.log_ratio},
      {"exponential_rate", alt.exponential.rate},
      {"lr_lognormal", alt.versus_lognormal.normalized_ratio},
      {"p_lognormal", alt.versus_lognormal.p_value},
      {"log_ratio_lognormal", alt.versus_lognormal.log_ratio},
      {"lognormal_mu", alt.lognormal.mu()},
      {"lognormal_sigma", alt.lognormal.sigma()},
      {"lognormal_converged", alt.lognormal.converged},
      {"bootstrap_replicates", o.bootstrap},
      {"bootstrap_failed", a.bootstrap.failed},
      {"alpha_bootstrap_sd", a.bootstrap.alpha_sd},
      {"xmin_bootstrap_sd", a.bootstrap.xmin_sd},
      {"n_tail_bootstrap_sd", a.bootstrap.n_tail_sd},
      {"seed", o.seed},
      {"loglog_slope", a.log_log.ok ? a.log_log.slope : no_fit},
      {"loglog_slope_error", a.log_log.ok ? a.log_log.slope_error : no_fit},
      {"bins_per_decade", o.bins_per_decade},
  };
}

void print_json(std::FILE* out, const std::string& source, const Json& fields) {
  Json report = {{"input", source}};
  for (const auto& [key, value] : fields.items()) report[key] = value;
  fmt::print(out, "{}\n", store::dump_json(report, 2));
}

void print_table(std::FILE* out, const AvalancheOptions& o, const std::string& source,
                 const std::string& quantity, const PowerLawAnalysis& a) {
  const auto& f = a.fit;
  const auto& alt = a.alternatives;
  const bool boot = o.bootstrap > 0;
  fmt::print(out, "Discrete power-law fit (Clauset, Shalizi & Newman 2009) of {} from {}\n",
             quantity, source);
  fmt::print(out, "  {:<34} {}\n", "values", f.n);
  fmt::print(out, "  {:<34} {:.4f}  ± {:.4f} (Fisher){}\n", "alpha", f.alpha, f.sigma,
             boot ? fmt::format("  ± {:.4f} (bootstrap)", a.bootstrap.alpha_sd) : "");
  fmt::print(out, "  {:<34} {}{}\n", "xmin", f.xmin,
             boot ? fmt::format("  ± {:.1f} (bootstrap)", a.bootstrap.xmin_sd) : "");
  fmt::print(out, "  {:<34} {}{}\n", "n_tail", f.n_tail,
             boot ? fmt::format("  ± {:.0f} (bootstrap)", a.bootstrap.n_tail_sd) : "");
  fmt::print(out, "  {:<34} {:.5f}  ({} xmin candidates)\n", "KS distance", f.ks_distance,
             f.candidates);
  if (boot)
    fmt::print(out, "  {:<34} {:.3f}  ({} synthetic sets, seed {})\n", "goodness-of-fit p",
               a.goodness_of_fit.p_value, a.goodness_of_fit.replicates, o.seed);
  fmt::print(out, "  {:<34} R/(σ√n) = {:+.3f}  p = {:.3g}  (λ = {:.4g})\n",
             "LR vs discrete exponential", alt.versus_exponential.normalized_ratio,
             alt.versus_exponential.p_value, alt.exponential.rate);
  fmt::print(out, "  {:<34} R/(σ√n) = {:+.3f}  p = {:.3g}  (μ = {:.4g}, σ = {:.4g}{})\n",
             "LR vs discrete log-normal", alt.versus_lognormal.normalized_ratio,
             alt.versus_lognormal.p_value, alt.lognormal.mu(), alt.lognormal.sigma(),
             alt.lognormal.converged ? "" : ", not converged");
  if (a.log_log.ok)
    fmt::print(out, "  {:<34} {:.4f}  ± {:.4f}  ({} bins; biased, the paper's method)\n",
               "log-log least-squares slope", a.log_log.slope, a.log_log.slope_error,
               a.log_log.bins_used);
  fmt::print(out, "  (R > 0 favours the power law; small p means the sign of R is significant)\n");
}

// The values to fit, whichever source they come from; waiting times are taken per run.
struct Sample {
  std::vector<std::int64_t> values;
  std::string source, quantity, caption;
  std::vector<std::string> run_ids;
  std::string query_json;
};

Sample load_sample(const AvalancheOptions& o, const AnalyzeIo& io) {
  Sample sample;
  std::vector<std::vector<std::int64_t>> series;
  if (o.query.database.empty() == o.input.empty())
    fail(io, "avalanches", {"give either --input FILE or a result DATABASE"});
  if (!o.input.empty()) {
    auto data = read_integer_series(o.input);
    if (!data) fail(io, "avalanches", data.error());
    series.push_back(std::move(*data));
    sample.source = o.input, sample.quantity = "avalanche size";
  } else {
    if (!io.database.load)
      fail(io, "avalanches", {"this build reads no result databases (analysis/db not linked)"});
    auto db = io.database.load(o.query);
    if (!db) fail(io, "avalanches", db.error());
    series = std::move(db->per_run);
    sample.source = o.query.database, sample.quantity = db->quantity, sample.caption = db->source;
    sample.run_ids = std::move(db->run_ids), sample.query_json = db->options_json;
  }
  if (o.waiting_threshold && *o.waiting_threshold < 1)
    fail(io, "avalanches",
         {fmt::format("--waiting-times threshold {} must be >= 1", *o.waiting_threshold)});
  for (const auto& s : series) {
    const auto part = o.waiting_threshold ? waiting_times(s, *o.waiting_threshold) : s;
    sample.values.insert(sample.values.end(), part.begin(), part.end());
  }
  if (o.waiting_threshold)
    sample.quantity = fmt::format("waiting time (drops) between avalanches ({} >= {})",
                                  sample.quantity, *o.waiting_threshold);
  if (sample.caption.empty()) sample.caption = fmt::format("data: {}", o.input);
  return sample;
}

// The options that change the numbers: the key of the analyses row, with the runs.
std::string options_json(const AvalancheOptions& o, const Sample& s) {
  const Json options = {
      {"bins_per_decade", o.bins_per_decade},
      {"bootstrap", o.bootstrap},
      {"query", Json::parse(s.query_json)},
      {"seed", o.seed},
      {"waiting_threshold", o.waiting_threshold ? Json(*o.waiting_threshold) : Json(nullptr)},
      {"xmin", o.xmin ? Json(*o.xmin) : Json(nullptr)}};
  return store::dump_json(options);
}

void run(const AvalancheOptions& o, const AnalyzeIo& io) {
  const Sample sample = load_sample(o, io);
  const bool from_db = !o.query.database.empty();
  PowerLawAnalysisOptions options;
  options.fit.fixed_xmin = o.xmin;
  options.bootstrap = {o.bootstrap, o.seed, o.threads};
  options.bins_per_decade = o.bins_per_decade;
  auto analysis = analyse_power_law(sample.values, options);
  if (!analysis)
    fail(io, "avalanches", {fmt::format("{}: {}", sample.source, analysis.error().message)});
  const Json fields = report_fields(o, sample.quantity, *analysis);
  if (from_db) {
    Json result = fields;
    result["runs"] = sample.run_ids.size();
    auto saved = io.database.save(o.query.database, "avalanches", options_json(o, sample),
                                  sample.run_ids, store::dump_json(result));
    if (!saved) fail(io, "avalanches", saved.error());
  }
  if (o.json)
    print_json(io.out, sample.source, fields);
  else
    print_table(io.out, o, sample.source, sample.quantity, *analysis);
  std::filesystem::path prefix = o.plot_prefix;
  if (prefix.empty() && from_db && !o.no_plot) {
    const std::filesystem::path db(o.query.database);
    prefix = db.parent_path() / fmt::format("{}-avalanches-{}{}", db.stem().string(),
                                            o.query.measure, o.waiting_threshold ? "-waiting" : "");
  }
  if (!prefix.empty() && !o.no_plot) {
    const auto spec = power_law_plot(
        *analysis, sample.quantity,
        fmt::format("{} ({} values); discrete MLE after Clauset, Shalizi & Newman 2009",
                    sample.caption, analysis->fit.n));
    auto files = write_plot(spec, prefix);
    if (!files) fail(io, "avalanches", files.error());
    if (!o.json) fmt::print(io.out, "plot: {} and {}\n", files->png.string(), files->svg.string());
  }
}

}  // namespace

void register_avalanches_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<AvalancheOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "avalanches", "Fit avalanche sizes (or waiting times) as a discrete power law");
  auto* input =
      sub->add_option("--input", options->input, "Text file of non-negative integers, one per line")
          ->check(CLI::ExistingFile);
  sub->add_option("database", options->query.database,
                  "Result database to read instead of --input (sandpile run --db FILE)")
      ->check(CLI::ExistingFile)
      ->excludes(input);
  auto* study =
      sub->add_option("--study", options->query.study, "Database: only this study's runs");
  sub->add_option("--run", options->query.runs, "Database: only these runs (id or unique prefix)")
      ->excludes(study);
  sub->add_option("--measure", options->query.measure,
                  "Database: size (avalanche_size), mass (mass_lost_kg in grain masses) or "
                  "slope (|d_slope_deg| in --bin degrees)")
      ->capture_default_str()
      ->check(CLI::IsMember({"size", "mass", "slope"}));
  sandpile::cli::default_in_words(
      sub->add_option("--bin", options->query.bin,
                      "Database: unit of mass or slope (kg or deg; default one grain mass or "
                      "0.1 deg)"))
      ->check(sandpile::cli::positive_number());
  sub->add_flag("--no-plot", options->no_plot, "Database: write no plot");
  sub->add_flag("--json", options->json, "Print the results as JSON");
  sub->add_option("--bootstrap", options->bootstrap,
                  "Replicates of the bootstrap and of the goodness-of-fit test (0 skips both)")
      ->capture_default_str();
  sub->add_option("--seed", options->seed, "Seed of the bootstraps")->capture_default_str();
  sub->add_option("--threads", options->threads,
                  "Worker threads for the bootstraps (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1024u));
  sub->add_option("--plot", options->plot_prefix,
                  "Write PREFIX.png, PREFIX.svg (and .dat, .gp) with gnuplot (database default: "
                  "next to it)");
  sub->add_option("--waiting-times", options->waiting_threshold,
                  "Fit the waiting times (in drops) between sizes >= THRESHOLD instead");
  sub->add_option("--xmin", options->xmin, "Fix xmin instead of choosing it by the KS distance")
      ->check(sandpile::cli::integer_at_least(1));
  sub->add_option("--bins-per-decade", options->bins_per_decade,
                  "Log bins per decade for the histogram and the log-log slope")
      ->capture_default_str()
      ->check(sandpile::cli::positive_number());
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::cli
