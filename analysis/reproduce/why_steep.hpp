// Issue #34, item 2: what makes a 300-grain pile steep? The sensitivity study
// (studies/paper/why/sensitivity_300.toml) varies one factor at a time against the medium
// variant's own scene, its first set; whatever sets the file holds are the variants. Per variant:
// Φ(300) with its Student-t interval and the interval one pile falls in (the paper's single run
// at ≈ 21° is one pile); its difference from the reference set, Welch's t on the two sets of
// piles (different piles: a factor changes every drop, so the seeds do not pair them), and
// whether the factor moves Φ by at least 1°, cannot, or cannot be told yet with the seeds needed.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/few_seeds.hpp"
#include "analysis/reproduce/follow_up_registry.hpp"
#include "analysis/two_sample.hpp"

namespace sandpile::reproduce {

// The paper's Φ at N = 300 (section 3.1, one run): the value a variant's single pile is held to.
inline constexpr double paper_slope_deg = 21.0;

struct VariantPiles {
  std::string label;            // the set's overrides, e.g. "grain.spread=0.2"
  std::vector<double> phi_deg;  // one per done pile
  std::size_t planned = 0;
};

struct VariantEffect {
  std::string label;
  std::size_t piles = 0, planned = 0;
  std::optional<analysis::Sample> phi;                 // two piles or more
  std::optional<analysis::MeanDifference> difference;  // this set − the reference (Welch)
  analysis::Interval difference_ci95{NAN, NAN};        // difference ± t95(Welch dof)·error
  // disagree: moves Φ by at least 1° (the interval wholly outside ±1°); agree: by less (within
  // it); undetermined otherwise, with the seeds per set that would decide it at 80 % power.
  Verdict moves = Verdict::undetermined;
  std::optional<std::size_t> seeds_each;
  bool holds_paper = false;  // paper_slope_deg within one pile's 95 % prediction interval
};

// variants.front() is the reference; its own row has no difference.
std::vector<VariantEffect> sensitivity_effects(const std::vector<VariantPiles>& variants);
// "yes, by ≥ 1°", "no, within ±1°", "undetermined; 12 seeds per set would decide it at 80 %
// power", "n/a (1 pile)".
std::string moves_text(const VariantEffect& effect);

FollowUpSection reproduce_why_steep(const FollowUpContext& ctx, const FollowUpStudy& study);

}  // namespace sandpile::reproduce
