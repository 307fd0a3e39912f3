// The N = 300 sensitivity follow-up: the sets of the study file in their order, the first the
// reference; Φ per pile after the first half of its drops, as Fig. 3 reads Φ(300).
#include "analysis/reproduce/why_steep.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/db/sleeping_comparison.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/follow_up_source.hpp"
#include "analysis/reproduce/pile_size_effect.hpp"
#include "analysis/seeds_to_decide.hpp"

namespace sandpile::reproduce {
namespace {

// A run's label is its set's overrides followed by " seed=N".
std::string set_label(const std::string& run_label) {
  const auto at = run_label.rfind(" seed=");
  return at == std::string::npos ? run_label : run_label.substr(0, at);
}

std::string interval_or_na(const std::optional<analysis::Sample>& s, bool prediction) {
  if (!s) return "–";
  return interval_text(prediction ? s->prediction95 : s->ci95, 2);
}

analysis::PlotSpec effects_plot(const std::vector<VariantEffect>& effects,
                                const std::string& caption) {
  analysis::PlotSpec spec;
  spec.title = "Φ(300) per variant of the sensitivity study";
  spec.x_label = "variant (numbered as in the table; 1 = the reference)";
  spec.y_label = "Φ over drops 151–300 [deg]";
  spec.caption = caption;
  analysis::PointSeries means{"mean with its Student-t 95 % interval", {}, {}, {}};
  for (std::size_t k = 0; k < effects.size(); ++k) {
    const auto& e = effects[k];
    if (!e.phi) continue;
    means.x.push_back(static_cast<double>(k + 1));
    means.y.push_back(e.phi->mean);
    means.y_error.push_back(e.phi->ci95.high - e.phi->mean);
  }
  spec.points.push_back(std::move(means));
  const double right = static_cast<double>(effects.size()) + 0.5;
  spec.lines.push_back(
      {"the paper, one run: ≈ 21°", {0.5, right}, {paper_slope_deg, paper_slope_deg}, {}, {}, 0});
  if (!effects.empty() && effects.front().phi)
    spec.lines.push_back({"the reference set's mean",
                          {0.5, right},
                          {effects.front().phi->mean, effects.front().phi->mean},
                          {},
                          {},
                          0});
  spec.x_range = {0.5, right};
  return spec;
}

}  // namespace

std::vector<VariantEffect> sensitivity_effects(const std::vector<VariantPiles>& variants) {
  std::vector<VariantEffect> out;
  for (const auto& v : variants) {
    VariantEffect e;
    e.label = v.label;
    e.piles = v.phi_deg.size();
    e.planned = v.planned;
    if (e.piles >= 2) {
      e.phi = analysis::sample_of(v.phi_deg);
      e.holds_paper =
          e.phi->prediction95.low <= paper_slope_deg && paper_slope_deg <= e.phi->prediction95.high;
    }
    out.push_back(std::move(e));
  }
  if (out.empty() || !out.front().phi) return out;
  const auto& reference = variants.front().phi_deg;
  for (std::size_t k = 1; k < out.size(); ++k) {
    auto& e = out[k];
    if (!e.phi) continue;
    e.difference = analysis::welch_difference(variants[k].phi_deg, reference);
    const double half = analysis::t_quantile95(e.difference->dof) * e.difference->error;
    e.difference_ci95 = {e.difference->difference - half, e.difference->difference + half};
    // negligible(): agree within ±1°, disagree wholly outside, which is "moves".
    e.moves = negligible(e.difference_ci95, slope_resolution_deg);
    if (e.moves == Verdict::undetermined)
      e.seeds_each = analysis::seeds_each_to_decide(
          distance_to_decide_negligible(e.difference->difference, slope_resolution_deg), e.phi->sd,
          out.front().phi->sd);
  }
  return out;
}

std::string moves_text(const VariantEffect& e) {
  if (!e.difference) return fmt::format("n/a ({} pile(s))", e.piles);
  switch (e.moves) {
    case Verdict::disagree:
      return fmt::format("yes, by ≥ {}°", slope_resolution_deg);
    case Verdict::agree:
      return fmt::format("no, within ±{}°", slope_resolution_deg);
    default:
      break;
  }
  if (!e.seeds_each)
    return fmt::format("undetermined; more than {} seeds per set would be needed",
                       analysis::max_seeds);
  return fmt::format("undetermined; {} seeds per set would decide it at 80 % power", *e.seeds_each);
}

FollowUpSection reproduce_why_steep(const FollowUpContext& ctx, const FollowUpStudy& study) {
  if (!std::filesystem::exists(follow_up_store(ctx.why_dir, study)))
    return follow_up_not_run(study);
  auto opened = open_follow_up(ctx, study);
  if (auto* unavailable = std::get_if<FollowUpSection>(&opened)) return std::move(*unavailable);
  auto& [plan, reader] = std::get<FollowUpSource>(opened);
  // The sets in plan order; the runs of this build's ids (another model version's differ),
  // read from the whole store, whichever study registered them.
  std::vector<VariantPiles> variants;
  std::map<std::string, std::size_t> variant_of_id;
  for (const auto& r : plan.runs) {
    const std::string label = set_label(r.label);
    std::size_t k = 0;
    while (k < variants.size() && variants[k].label != label) ++k;
    if (k == variants.size()) variants.push_back({label, {}, 0});
    ++variants[k].planned;
    variant_of_id[r.id] = k;
  }
  auto rows = reader->select_runs({});
  std::size_t done = 0;
  std::int64_t grains = 0;
  std::vector<std::string> ids;
  if (rows)
    for (const auto& r : *rows) {
      const auto it = variant_of_id.find(r.id);
      if (it == variant_of_id.end()) continue;
      auto pile = analysis::db::summarise_pile(*reader, r, transient_fraction, tenth_of(r.grains));
      if (!pile) continue;
      variants[it->second].phi_deg.push_back(pile->phi_deg);
      grains = std::max(grains, r.grains);
      ids.push_back(r.id);
      ++done;
    }

  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.store_found = true;
  s.done = done;
  s.planned = plan.runs.size();
  s.complete = s.done == s.planned && s.planned > 0;
  const std::string window =
      grains > 0 ? fmt::format("drops {}–{}", grains / 2 + 1, grains) : "the second half";
  std::string& b = s.body;
  b = fmt::format(
      "Study `studies/paper/why/{}.toml`, store `{}`: it decides {}. {} of {} runs done. Φ per "
      "pile is the mean over {} (as Fig. 3 reads Φ(300)); each variant's mean with its Student-t "
      "95 % interval, the interval one more pile would fall in (the paper's value is one run), "
      "and its difference from the reference set (the first, the medium variant's scene) by "
      "Welch's t: a factor changes every drop, so piles of the same seed are not pairs.\n\n"
      "| # | variant | piles | Φ [deg] | 95 % | one pile, 95 % | − reference [deg] | 95 % "
      "(Welch) | moves Φ by ≥ {}°? | {}° within one pile's interval? |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n",
      study.key, follow_up_store_name(study), study.decides, s.done, s.planned, window,
      slope_resolution_deg, paper_slope_deg);
  const auto effects = sensitivity_effects(variants);
  std::vector<std::string> moving, open, holding;
  for (std::size_t k = 0; k < effects.size(); ++k) {
    const auto& e = effects[k];
    const std::string name = k == 0 ? e.label + " (reference)" : e.label;
    b +=
        fmt::format("| {} | {} | {} of {} | {} | {} | {} | {} | {} | {} | {} |\n", k + 1, name,
                    e.piles, e.planned, e.phi ? value_pm(e.phi->mean, e.phi->error, 2) : "–",
                    interval_or_na(e.phi, false), interval_or_na(e.phi, true),
                    e.difference ? value_pm(e.difference->difference, e.difference->error, 2) : "–",
                    e.difference ? interval_text(e.difference_ci95, 2) : "–",
                    k == 0 ? "–" : moves_text(e), e.phi ? (e.holds_paper ? "yes" : "no") : "–");
    if (k > 0 && e.difference && e.moves == Verdict::disagree) moving.push_back(e.label);
    if (k > 0 && e.difference && e.moves == Verdict::undetermined) open.push_back(e.label);
    if (e.phi && e.holds_paper) holding.push_back(e.label);
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "`" : ", `") + x + "`";
    return out.empty() ? std::string("none") : out;
  };
  b += fmt::format(
      "\nFactors that move Φ({}) by ≥ {}°: {}. Undetermined: {}. Variants whose one-pile 95 % "
      "interval holds the paper's {}°: {}. This study does not grow piles to 1100 grains: "
      "whether a variant gives ≈ {}° there too is not measured here.\n\n",
      grains > 0 ? grains : 300, slope_resolution_deg, list(moving), list(open), paper_slope_deg,
      list(holding), paper_slope_deg);
  if (ctx.figures && done > 0)
    b +=
        ctx.figures->plot(effects_plot(effects, analysis::db::describe_source(reader->path(), ids)),
                          "why-steep-300", "Φ(300) per variant of the sensitivity study") +
        "\n\n";
  if (s.complete)
    s.reason = fmt::format(
        "N = {} sensitivity: factors moving Φ by ≥ {}°: {}; undetermined: {}; the paper's {}° "
        "within one pile's interval for {}",
        grains, slope_resolution_deg, list(moving), list(open), paper_slope_deg, list(holding));
  return s;
}

}  // namespace sandpile::reproduce
