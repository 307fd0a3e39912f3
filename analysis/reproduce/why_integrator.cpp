// The integrator follow-up: piles of the store paired by seed; the header says what is compared.
#include "analysis/reproduce/why_integrator.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/db/sleeping_comparison.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/follow_up_source.hpp"
#include "analysis/reproduce/pile_size_effect.hpp"
#include "analysis/seeds_to_decide.hpp"
#include "analysis/two_sample.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {
namespace {

using analysis::db::PileSummary;

enum class Arm { gear6, verlet, other };

// The plan's canonical params_json (sorted keys, no spaces) names the integrator.
Arm arm_of(const std::string& params_json) {
  if (params_json.find("\"integrator\":\"gear6\"") != std::string::npos) return Arm::gear6;
  if (params_json.find("\"integrator\":\"verlet\"") != std::string::npos) return Arm::verlet;
  return Arm::other;
}

struct Pair {
  std::optional<PileSummary> gear6, verlet;
};

double tail_rate(const PileSummary& p) {
  return p.drops > 0 ? 100.0 * static_cast<double>(p.tail) / static_cast<double>(p.drops)
                     : std::nan("");
}

std::optional<analysis::PairedDifference> paired(const std::vector<const Pair*>& pairs,
                                                 double (*value)(const PileSummary&)) {
  if (pairs.size() < 2) return std::nullopt;
  std::vector<double> g, v;
  for (const auto* p : pairs) g.push_back(value(*p->gear6)), v.push_back(value(*p->verlet));
  return analysis::paired_difference(g, v);
}

std::string paired_text(const std::optional<analysis::PairedDifference>& d, int digits) {
  if (!d) return "n/a (fewer than 2 pairs)";
  return fmt::format("{}, 95 % {} (t on {:.0f} dof)", value_pm(d->mean, d->error, digits),
                     interval_text(d->ci95, digits), d->dof);
}

double spread_of(const std::vector<double>& values) {
  if (values.size() < 2) return std::nan("");
  return analysis::sample_of(values).sd;
}

}  // namespace

IntegratorDecision decide_integrator(const std::optional<analysis::PairedDifference>& phi,
                                     std::size_t pairs_done, std::size_t pairs_planned,
                                     double one_side_sd) {
  IntegratorDecision d;
  if (phi && phi->pairs >= 2)
    d.pairs_needed = analysis::pairs_to_decide(
        distance_to_decide_negligible(phi->mean, slope_resolution_deg), phi->sd);
  else if (std::isfinite(one_side_sd)) {
    // No pair yet: two independent piles of the same spread differ by √2 of it; the true
    // difference taken as 0, so the interval has the whole margin to fit in.
    d.pairs_needed = analysis::pairs_to_decide(slope_resolution_deg, std::sqrt(2.0) * one_side_sd);
    d.from_one_side = true;
  }
  if (pairs_done < pairs_planned || !phi) {
    d.text = fmt::format("undetermined ({} of {} pairs done)", pairs_done, pairs_planned);
    return d;
  }
  d.verdict = negligible(phi->ci95, slope_resolution_deg);
  d.text = d.verdict == Verdict::agree
               ? fmt::format("the integrators agree within ±{}°", slope_resolution_deg)
           : d.verdict == Verdict::disagree
               ? fmt::format("the integrators differ by more than {}°", slope_resolution_deg)
               : fmt::format("undetermined ({} of {} pairs done)", pairs_done, pairs_planned);
  return d;
}

FollowUpSection reproduce_why_integrator(const FollowUpContext& ctx, const FollowUpStudy& study) {
  auto opened = open_follow_up(ctx, study);
  if (auto* unavailable = std::get_if<FollowUpSection>(&opened)) return std::move(*unavailable);
  auto& [plan, reader] = std::get<FollowUpSource>(opened);
  // The planned runs of this build: a run of another model version has another id.
  std::map<std::string, std::pair<Arm, std::int64_t>> planned;
  std::map<std::int64_t, int> arms_of_seed;
  for (const auto& r : plan.runs) {
    planned[r.id] = {arm_of(r.params_json), static_cast<std::int64_t>(r.seed)};
    ++arms_of_seed[static_cast<std::int64_t>(r.seed)];
  }
  std::size_t pairs_planned = 0;
  for (const auto& [seed, arms] : arms_of_seed) pairs_planned += arms == 2;
  auto rows = reader->select_runs({plan.name, {}});
  std::vector<analysis::db::RunRow> done;
  if (rows)
    for (auto& r : *rows)
      if (planned.contains(r.id)) done.push_back(std::move(r));

  std::map<std::int64_t, Pair> by_seed;
  std::vector<double> phi_gear6, phi_verlet;
  std::vector<std::int64_t> sizes_gear6, sizes_verlet;
  std::int64_t grains = 0;
  for (const auto& r : done) {
    grains = std::max(grains, r.grains);
    auto pile = analysis::db::summarise_pile(*reader, r, transient_fraction, tenth_of(r.grains));
    if (!pile) continue;
    const Arm arm = planned.at(r.id).first;
    auto& pair = by_seed[r.seed];
    auto& sizes = arm == Arm::gear6 ? sizes_gear6 : sizes_verlet;
    sizes.insert(sizes.end(), pile->sizes.begin(), pile->sizes.end());
    (arm == Arm::gear6 ? phi_gear6 : phi_verlet).push_back(pile->phi_deg);
    (arm == Arm::gear6 ? pair.gear6 : pair.verlet) = std::move(*pile);
  }
  std::vector<const Pair*> pairs;
  for (const auto& [seed, pair] : by_seed)
    if (pair.gear6 && pair.verlet) pairs.push_back(&pair);

  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.store_found = true;
  s.done = done.size();
  s.planned = plan.runs.size();
  s.complete = s.done == s.planned && s.planned > 0;
  const int tail = tenth_of(grains > 0 ? grains : 1100);
  const std::string window =
      grains > 0 ? fmt::format("drops {}–{}", grains / 2 + 1, grains) : "the second half";
  std::string& b = s.body;
  b = fmt::format(
      "Study `studies/paper/why/{}.toml`, store `{}`: it decides {}. {} of {} runs done, {} of {} "
      "pairs (a seed with both integrators done). Per pile: Φ (Eq. 13) and the flank fit over "
      "{}, mean N_A and the avalanches of ≥ {} grains over all drops (both arms grow by the same "
      "protocol), the drops that ran to the time cap.\n\n"
      "| seed | integrator | Φ [deg] | flank fit [deg] | mean N_A | N_A ≥ {} per 100 drops | "
      "drops at the cap |\n|---|---|---|---|---|---|---|\n",
      study.key, follow_up_store_name(study), study.decides, s.done, s.planned, pairs.size(),
      pairs_planned, window, tail, tail);
  for (const auto& [seed, pair] : by_seed)
    for (const auto* pile : {&pair.gear6, &pair.verlet})
      if (*pile)
        b += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {} |\n", seed,
                         pile == &pair.gear6 ? "Gear-6" : "Verlet at t_c/10", (*pile)->phi_deg,
                         (*pile)->phi_fit_deg, (*pile)->mean_size, tail_rate(**pile),
                         (*pile)->unsettled);
  if (by_seed.empty()) b += "| – | – | – | – | – | – | – |\n";

  const auto phi = paired(pairs, [](const PileSummary& p) { return p.phi_deg; });
  const auto fit = paired(pairs, [](const PileSummary& p) { return p.phi_fit_deg; });
  const auto size = paired(pairs, [](const PileSummary& p) { return p.mean_size; });
  const auto rate = paired(pairs, tail_rate);
  b += fmt::format(
      "\nPaired by seed, Gear-6 − Verlet, Student t over the pairs:\n\n"
      "| quantity | Gear-6 − Verlet | decision |\n|---|---|---|\n");
  const double one_side =
      std::isfinite(spread_of(phi_gear6)) ? spread_of(phi_gear6) : spread_of(phi_verlet);
  const IntegratorDecision decision = decide_integrator(phi, pairs.size(), pairs_planned, one_side);
  std::string take;
  if (decision.verdict == Verdict::undetermined) {
    take = decision.pairs_needed
               ? fmt::format("; {} pairs would decide it at 80 % power", *decision.pairs_needed)
               : fmt::format("; more than {} pairs would be needed", analysis::max_seeds);
    if (decision.from_one_side)
      take += fmt::format(
          " if the Gear-6 piles spread as the {} ({} piles, sd {:.2f}°) and the two "
          "integrators gave the same mean (no pair yet to measure the spread of a difference)",
          std::isfinite(spread_of(phi_gear6)) ? "Gear-6 ones" : "Verlet ones",
          std::isfinite(spread_of(phi_gear6)) ? phi_gear6.size() : phi_verlet.size(), one_side);
    else if (decision.pairs_needed)
      take += " from the spread of the differences measured";
  }
  b += fmt::format("| Φ, {} [deg] | {} | {}{} |\n", window, paired_text(phi, 2), decision.text,
                   take);
  b += fmt::format("| flank fit [deg] | {} | – |\n", paired_text(fit, 2));
  b += fmt::format("| mean N_A | {} | – |\n", paired_text(size, 2));
  b += fmt::format("| N_A ≥ {} per 100 drops | {} | – |\n", tail, paired_text(rate, 2));
  std::string ks;
  for (const auto* p : pairs) {
    const auto test = analysis::ks_two_sample(p->gear6->sizes, p->verlet->sizes);
    ks += fmt::format("{}seed {}: D = {:.3f}, p = {:.2f}", ks.empty() ? "" : "; ",
                      p->gear6->run.seed, test.statistic, test.p_value);
  }
  b += fmt::format("| avalanche sizes, two-sample KS per pair | {} | – |\n",
                   ks.empty() ? "no pair yet" : ks);
  if (!sizes_gear6.empty() && !sizes_verlet.empty()) {
    const auto pooled = analysis::ks_two_sample(sizes_gear6, sizes_verlet);
    b += fmt::format(
        "| avalanche sizes, KS over the pooled drops of each side | D = {:.3f}, p = {:.2f} (drops "
        "of one pile are correlated: read beside the pairs) | – |\n",
        pooled.statistic, pooled.p_value);
  }
  b += "\n";
  if (s.complete && phi)
    s.reason = fmt::format("Gear-6 − Verlet at t_c/10 on the same seeds, Φ over {}: {}, {}", window,
                           paired_text(phi, 2), decision.text);
  return s;
}

}  // namespace sandpile::reproduce
