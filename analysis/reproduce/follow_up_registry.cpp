// The follow-up table and the dispatch to each study's analysis.
#include "analysis/reproduce/follow_up_registry.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "analysis/reproduce/row_names.hpp"
#include "analysis/reproduce/why_exponent.hpp"
#include "analysis/reproduce/why_integrator.hpp"
#include "analysis/reproduce/why_round.hpp"
#include "analysis/reproduce/why_steep.hpp"

namespace sandpile::reproduce {

std::vector<std::string> FollowUpStudy::explains(Variant variant) const {
  switch (id) {
    case FollowUpId::integrator_1100:
      return {row_name::composite_slope(pile_sizes(variant).composite_large)};
    case FollowUpId::round_1800: {
      const auto sizes = pile_sizes(variant);
      return {row_name::round_flattens(sizes.round_small, sizes.round_large)};
    }
    case FollowUpId::steep_300:
      return {row_name::composite_slope(pile_sizes(variant).composite_small)};
    case FollowUpId::exponent_size:
      return {std::string(row_name::size_exponent)};
  }
  return {};
}

const std::vector<FollowUpStudy>& follow_up_studies() {
  static const std::vector<FollowUpStudy> table{
      {FollowUpId::integrator_1100,
       "integrator_1100",
       "Does the integrator change the 1100-grain pile?",
       "whether Gear-6 at its default step (the paper's integrator) and velocity Verlet at "
       "t_c/10 (the medium variant's composite piles) give the same Φ at N = 1100 within ±1°, "
       "pile by pile on the same seeds",
       {Variant::medium, Variant::full}},
      {FollowUpId::round_1800,
       "round_1800",
       "Round grains at the paper's size, N = 1800",
       "whether round grains with friction, at the step of friction revision 2, come to rest and "
       "go on flattening up to the paper's N = 1800",
       {Variant::medium}},
      {FollowUpId::steep_300,
       "sensitivity_300",
       "What makes a 300-grain pile steep?",
       "which factor of the scene, varied one at a time against the medium variant's own "
       "300-grain piles, moves Φ(300) by at least 1°, and whether any of them gives the paper's "
       "≈ 21° for one pile",
       {Variant::medium}},
      {FollowUpId::exponent_size,
       "platform_sizes",
       "The avalanche exponent's finite size",
       "how the avalanche sizes on the finite platform scale with its length P (the moment "
       "analysis: τ and the cutoff exponent D), and so which exponent the maximum-likelihood "
       "fit of Fig. 7 would give on the paper's 820 mm platform",
       {Variant::medium},
       {"platform_480"}},
  };
  return table;
}

std::filesystem::path follow_up_study_file(const std::filesystem::path& studies_dir,
                                           const FollowUpStudy& study) {
  return studies_dir / "why" / fmt::format("{}.toml", study.key);
}

std::filesystem::path follow_up_store(const std::filesystem::path& why_dir,
                                      const FollowUpStudy& study) {
  return why_dir / fmt::format("{}.sqlite", study.key);
}

std::string follow_up_store_name(const FollowUpStudy& study) {
  return fmt::format("studies/paper/why/{}.sqlite", study.key);
}

std::vector<FollowUpSection> reproduce_follow_ups(const FollowUpContext& ctx) {
  std::vector<FollowUpSection> out;
  for (const auto& study : follow_up_studies()) {
    if (std::find(study.variants.begin(), study.variants.end(), ctx.variant) ==
        study.variants.end())
      continue;
    FollowUpSection section;
    switch (study.id) {
      case FollowUpId::integrator_1100:
        section = reproduce_why_integrator(ctx, study);
        break;
      case FollowUpId::round_1800:
        section = reproduce_why_round(ctx, study);
        break;
      case FollowUpId::steep_300:
        section = reproduce_why_steep(ctx, study);
        break;
      case FollowUpId::exponent_size:
        section = reproduce_why_exponent(ctx, study);
        break;
    }
    section.explains = study.explains(ctx.variant);
    out.push_back(std::move(section));
  }
  return out;
}

std::string follow_up_line(const FollowUpSection& section) {
  if (section.complete && !section.reason.empty())
    return fmt::format("{} ({})", section.reason, section.heading);
  if (section.not_run) return fmt::format("{}: not yet run", section.heading);
  if (!section.store_found)
    return fmt::format("{}: under way, its store is not in the repository yet", section.heading);
  return fmt::format("{}: under way, {} of {} runs done", section.heading, section.done,
                     section.planned);
}

}  // namespace sandpile::reproduce
