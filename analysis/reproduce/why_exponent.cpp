// The finite-size follow-up: runs grouped by platform length, their post-transient avalanches
// pooled per length, fitted per length and scaled across lengths.
#include "analysis/reproduce/why_exponent.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/db/analysis_record.hpp"
#include "analysis/effective_exponent.hpp"
#include "analysis/finite_size_scaling.hpp"
#include "analysis/log_binning.hpp"
#include "analysis/power_law_cutoff.hpp"
#include "analysis/power_law_fit.hpp"
#include "analysis/reproduce/figure_sections.hpp"
#include "analysis/reproduce/follow_up_source.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {
namespace {

constexpr double m_to_mm = 1e3;
// The Fig. 7 size of the medium variant: the m row is measured there.
constexpr double medium_platform_mm = 240.0;

struct Length {
  double mm = 0;
  std::size_t planned = 0, done = 0, still_filling = 0;
  std::size_t drops = 0;                 // post-transient drops, pooled
  std::vector<std::int64_t> sizes;       // N_A of those drops, zeros included (as Fig. 7)
  std::vector<std::int64_t> avalanches;  // N_A >= 1
  std::vector<std::string> ids;
  std::optional<analysis::PowerLawFit> pure;
  std::optional<analysis::CutoffFit> cutoff;
  bool decides() const { return pure && pure->n_tail >= min_tail && still_filling == 0; }
};

// The heap is still filling in the analysed half when its mean over the first tenth of that half
// lies more than two standard deviations of its steady fluctuation (over the last quarter of the
// run) below the steady level: a heap at rest fluctuates about the level, one still filling
// climbs to it.
bool still_filling(const std::vector<std::int64_t>& heap, std::size_t first_used) {
  if (heap.size() < 8 || first_used >= heap.size()) return true;
  auto mean_sd = [&](std::size_t from, std::size_t to) {
    double mean = 0, ss = 0;
    for (std::size_t k = from; k < to; ++k) mean += static_cast<double>(heap[k]);
    mean /= static_cast<double>(to - from);
    for (std::size_t k = from; k < to; ++k)
      ss += (static_cast<double>(heap[k]) - mean) * (static_cast<double>(heap[k]) - mean);
    return std::pair{mean,
                     to - from > 1 ? std::sqrt(ss / static_cast<double>(to - from - 1)) : 0.0};
  };
  const auto [level, sd] = mean_sd(heap.size() - heap.size() / 4, heap.size());
  const auto head =
      mean_sd(first_used, first_used + std::max<std::size_t>(1, (heap.size() - first_used) / 10));
  return head.first < level - 2 * sd;
}

// s_c = A·P^D: ln A as the mean over the lengths of ln s_c − D·ln P, s_c fitted at the common τ.
struct Amplitude {
  double log_a = NAN;
  std::vector<double> cutoffs;  // per length, at τ
};
Amplitude amplitude(const std::vector<Length*>& lengths, double tau, double D) {
  Amplitude out;
  double sum = 0;
  std::size_t n = 0;
  for (const auto* l : lengths) {
    const auto counts = analysis::count_values(l->sizes);
    if (!counts || !l->pure) {
      out.cutoffs.push_back(NAN);
      continue;
    }
    const auto fit = analysis::fit_power_law_cutoff(*counts, l->pure->xmin, tau);
    const double sc = fit && fit->rate > 0 ? fit->cutoff() : NAN;
    out.cutoffs.push_back(sc);
    if (std::isfinite(sc)) sum += std::log(sc) - D * std::log(l->mm), ++n;
  }
  if (n > 0) out.log_a = sum / static_cast<double>(n);
  return out;
}

double expected_exponent(double tau, double D, double log_a, double mm, std::int64_t xmin) {
  const double sc = std::exp(log_a + D * std::log(mm));
  return analysis::effective_exponent(tau, 1 / sc, xmin);
}

double sd_of(const std::vector<double>& v) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.size() < 2) return NAN;
  double mean = 0, ss = 0;
  for (double x : finite) mean += x;
  mean /= static_cast<double>(finite.size());
  for (double x : finite) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(finite.size() - 1));
}

std::string agreement_words(Verdict v) {
  return v == Verdict::agree      ? "the same within 2σ"
         : v == Verdict::disagree ? "**different** (more than 2σ apart)"
                                  : "undetermined";
}

std::string fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

}  // namespace

FollowUpSection reproduce_why_exponent(const FollowUpContext& ctx, const FollowUpStudy& study) {
  if (!std::filesystem::exists(follow_up_store(ctx.why_dir, study)))
    return follow_up_not_run(study);
  auto opened = open_follow_up(ctx, study);
  if (auto* unavailable = std::get_if<FollowUpSection>(&opened)) return std::move(*unavailable);
  auto& [plan, reader] = std::get<FollowUpSource>(opened);
  // The planned runs of both files, by platform length; platform_480 is optional: the study is
  // complete when the main file's runs are, and counts the larger platform when it is there.
  std::map<long, Length> by_length;  // key: length in µm, exact for the file's values
  std::map<std::string, long> length_of_id;
  std::size_t main_planned = plan.runs.size(), main_done = 0;
  std::set<std::string> main_ids;
  auto add_plan = [&](const sweep::Study& p, bool main) {
    for (const auto& r : p.runs) {
      const auto spec = r.spec();
      if (!spec.platform_length_m) continue;
      const long key = std::lround(*spec.platform_length_m * 1e6);
      auto& l = by_length[key];
      l.mm = *spec.platform_length_m * m_to_mm;
      if (!length_of_id.contains(r.id)) ++l.planned;
      length_of_id[r.id] = key;
      if (main) main_ids.insert(r.id);
    }
  };
  add_plan(plan, true);
  std::size_t planned = plan.runs.size();
  for (const auto& more : study.more_study_files) {
    try {
      const auto extra =
          sweep::load_study((ctx.studies_dir / "why" / fmt::format("{}.toml", more)).string());
      add_plan(extra, false);
      planned += extra.runs.size();
    } catch (const SceneError&) {
      // An unreadable optional file adds no length; the main study still reports.
    }
  }
  auto rows = reader->select_runs({});
  if (rows)
    for (const auto& r : *rows) {
      const auto it = length_of_id.find(r.id);
      if (it == length_of_id.end()) continue;
      auto sizes = reader->integer_column(r.id, "avalanche_size");
      auto heap = reader->integer_column(r.id, "grains_in_heap");
      if (!sizes || !heap) continue;
      auto& l = by_length[it->second];
      const auto first = static_cast<std::size_t>(
          std::floor(transient_fraction * static_cast<double>(sizes->size())));
      ++l.done;
      main_done += main_ids.contains(r.id);
      l.still_filling += still_filling(*heap, first);
      l.drops += sizes->size() - first;
      for (std::size_t k = first; k < sizes->size(); ++k) {
        l.sizes.push_back((*sizes)[k]);
        if ((*sizes)[k] >= 1) l.avalanches.push_back((*sizes)[k]);
      }
      l.ids.push_back(r.id);
    }

  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.store_found = true;
  s.planned = planned;
  for (const auto& [key, l] : by_length) s.done += l.done;
  s.complete = main_done == main_planned && main_planned > 0;

  std::vector<Length*> measured;  // lengths with a fit, ascending
  for (auto& [key, l] : by_length) {
    if (l.done == 0) continue;
    if (auto pure = analysis::fit_power_law(l.sizes)) {
      l.pure = *pure;
      if (auto counts = analysis::count_values(l.sizes))
        if (auto c = analysis::fit_power_law_cutoff(*counts, pure->xmin)) l.cutoff = *c;
      measured.push_back(&l);
    }
  }

  std::string& b = s.body;
  b = fmt::format(
      "Study `studies/paper/why/{}.toml` (and `platform_480.toml` into the same store), store "
      "`{}`: it decides {}. {} of {} runs done. Per platform length, the avalanche sizes N_A "
      "after the first {:.0f} % of each run, pooled over its seeds: the discrete power-law "
      "maximum likelihood with x_min by the KS distance (as Fig. 7), and at the same x_min the "
      "power law with an exponential cutoff, P(N_A) ∝ N_A^−α·e^(−N_A/s_c). A run is still "
      "filling when its heap over the first tenth of the analysed drops lies more than two "
      "standard deviations of its steady fluctuation (its last quarter) below the steady level; "
      "a fit decides only with ≥ {} avalanches ≥ x_min and no run still "
      "filling.\n\n"
      "| P [mm] | runs | post-transient drops | avalanches (N_A ≥ 1) | largest | still filling | "
      "α, no cutoff | x_min | ≥ x_min | α with cutoff | s_c [grains] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n",
      study.key, follow_up_store_name(study), study.decides, s.done, s.planned,
      100 * transient_fraction, min_tail);
  for (const auto& [key, l] : by_length) {
    const auto largest =
        l.avalanches.empty() ? 0 : *std::max_element(l.avalanches.begin(), l.avalanches.end());
    b += fmt::format("| {:.0f} | {} of {} | {} | {} | {} | {} | {} | {} | {}{} | {} | {} |\n", l.mm,
                     l.done, l.planned, l.drops, l.avalanches.size(), largest, l.still_filling,
                     l.pure ? value_pm(l.pure->alpha, l.pure->sigma, 3) : "–",
                     l.pure ? fmt::format("{}", l.pure->xmin) : "–",
                     l.pure ? fmt::format("{}", l.pure->n_tail) : "–",
                     l.pure && l.pure->n_tail < min_tail ? " (too few)" : "",
                     l.cutoff ? value_pm(l.cutoff->alpha, l.cutoff->alpha_error, 3) : "–",
                     l.cutoff && l.cutoff->rate > 0
                         ? value_pm(l.cutoff->cutoff(),
                                    l.cutoff->rate_error / (l.cutoff->rate * l.cutoff->rate), 1)
                         : "–");
  }

  // The moment analysis over the lengths whose avalanches have two distinct values.
  std::vector<analysis::SizeSample> samples;
  std::vector<Length*> scaled;
  for (auto* l : measured)
    if (l->avalanches.size() >= 2) {
      samples.push_back({l->mm, l->avalanches});
      scaled.push_back(l);
    }
  analysis::MomentScalingOptions options;
  const auto moments = analysis::moment_scaling(samples, options);
  if (!moments) {
    b += fmt::format(
        "\nMoment analysis across lengths: undetermined ({}); τ, D and the exponent expected at "
        "{:.0f} mm need at least three lengths with avalanches.\n\n",
        moments.error().message, paper_platform_mm);
    return s;
  }
  std::vector<std::string> weak;
  for (const auto* l : scaled)
    if (!l->decides())
      weak.push_back(fmt::format(
          "{:.0f} mm ({}{})", l->mm,
          l->pure->n_tail < min_tail ? fmt::format("{} avalanches ≥ x_min", l->pure->n_tail) : "",
          l->still_filling > 0
              ? fmt::format("{}{} run(s) still filling", l->pure->n_tail < min_tail ? ", " : "",
                            l->still_filling)
              : ""));
  b += fmt::format(
      "\nMoment analysis over {} lengths (avalanches N_A ≥ 1; {} bootstrap replicates resampling "
      "the avalanches within each length, seed {}): ln⟨N_A^q⟩ against ln P by least squares "
      "gives σ(q), and σ(q) = D(q + 1 − τ) over q = {}–{} gives D and τ.\n\n| q |",
      samples.size(), options.replicates, options.seed, options.q.front(), options.q.back());
  for (double q : moments->q) b += fmt::format(" {} |", q);
  b += "\n|---|";
  for (std::size_t k = 0; k < moments->q.size(); ++k) b += "---|";
  b += "\n| σ(q) |";
  for (std::size_t k = 0; k < moments->q.size(); ++k)
    b += fmt::format(" {} |", value_pm(moments->sigma[k], moments->sigma_error[k], 3));
  b += fmt::format("\n\nτ = {}, D = {} (P in mm).\n\n",
                   value_pm(moments->tau, moments->tau_error, 3),
                   value_pm(moments->D, moments->D_error, 3));

  // The exponent expected from the scaling at each length and at the paper's platform, at the
  // x_min of the Fig. 7 size (the length nearest the medium's 240 mm).
  const Length* reference = scaled.front();
  for (const auto* l : scaled)
    if (std::abs(l->mm - medium_platform_mm) < std::abs(reference->mm - medium_platform_mm))
      reference = l;
  const std::int64_t xmin = reference->pure->xmin;
  const Amplitude amp = amplitude(scaled, moments->tau, moments->D);
  std::vector<double> at_paper;
  std::vector<std::vector<double>> at_length(scaled.size());
  for (std::size_t r = 0; r < moments->tau_replicates.size(); ++r) {
    const double tau = moments->tau_replicates[r], D = moments->D_replicates[r];
    const Amplitude a = amplitude(scaled, tau, D);
    at_paper.push_back(expected_exponent(tau, D, a.log_a, paper_platform_mm, xmin));
    for (std::size_t k = 0; k < scaled.size(); ++k)
      at_length[k].push_back(
          expected_exponent(tau, D, a.log_a, scaled[k]->mm, scaled[k]->pure->xmin));
  }
  const double expected_paper =
      expected_exponent(moments->tau, moments->D, amp.log_a, paper_platform_mm, xmin);
  const double expected_paper_error = sd_of(at_paper);
  b += fmt::format(
      "The cutoff function: the exponential, its scale s_c = A·P^D with ln A the mean over the "
      "lengths of ln s_c − D·ln P, s_c fitted per length at the common τ (ln A = {}). The "
      "exponent expected from it is the value the maximum-likelihood fit of Fig. 7 converges to "
      "on P(N_A) ∝ N_A^−τ·e^(−N_A/s_c(P)) from the same x_min: the α whose pure power law has the "
      "same mean ln N_A (errors: the bootstrap replicates of τ and D, A refitted at each).\n\n"
      "| P [mm] | s_c at τ [grains] | α measured, no cutoff | α expected from the scaling |\n"
      "|---|---|---|---|\n",
      fixed(amp.log_a, 3));
  for (std::size_t k = 0; k < scaled.size(); ++k) {
    const auto* l = scaled[k];
    b += fmt::format(
        "| {:.0f} | {} | {} | {} |\n", l->mm, fixed(amp.cutoffs[k], 1),
        value_pm(l->pure->alpha, l->pure->sigma, 3),
        value_pm(expected_exponent(moments->tau, moments->D, amp.log_a, l->mm, l->pure->xmin),
                 sd_of(at_length[k]), 3));
  }
  b += fmt::format("| {:.0f} (the paper) | {} | – | {} (x_min = {}) |\n", paper_platform_mm,
                   fixed(std::exp(amp.log_a + moments->D * std::log(paper_platform_mm)), 1),
                   value_pm(expected_paper, expected_paper_error, 3), xmin);

  const double m_expected = -expected_paper;
  const double m_ours = -reference->pure->alpha, m_ours_error = reference->pure->sigma;
  const bool can_decide = weak.empty() && samples.size() >= 3;
  const Verdict against_paper =
      can_decide ? compare_value(m_expected, expected_paper_error, paper_size_exponent,
                                 paper_size_exponent_half_digit)
                 : Verdict::undetermined;
  const Verdict ours_against_expected =
      can_decide
          ? compare_value(m_ours, std::hypot(m_ours_error, expected_paper_error), m_expected, 0)
          : Verdict::undetermined;
  b += fmt::format(
      "\nThe m row ({:.0f} mm, m = {}) against the exponent expected at {:.0f} mm, m = {}: {}. "
      "The expected value against the paper's {} (does the platform's size account for it?): "
      "{}.{}\n\n",
      reference->mm, value_pm(m_ours, m_ours_error, 3), paper_platform_mm,
      value_pm(m_expected, expected_paper_error, 3), agreement_words(ours_against_expected),
      paper_size_exponent, agreement_words(against_paper),
      weak.empty() ? "" : fmt::format(" Undetermined while these lengths cannot decide: {}.", [&] {
        std::string out;
        for (const auto& w : weak) out += (out.empty() ? "" : "; ") + w;
        return out;
      }()));

  if (ctx.figures) {
    analysis::PlotSpec spec;
    spec.title = "Data collapse of the avalanche sizes across platform lengths";
    spec.x_label = fmt::format("N_A / P^D  (P in mm, D = {:.3f})", moments->D);
    spec.y_label = fmt::format("N_A^τ · P(N_A)  (τ = {:.3f})", moments->tau);
    spec.log_x = spec.log_y = true;
    std::vector<std::string> ids;
    for (const auto* l : scaled) {
      const auto c = analysis::collapse_points(analysis::log_binned_histogram(l->avalanches), l->mm,
                                               moments->tau, moments->D);
      spec.points.push_back({fmt::format("P = {:.0f} mm", l->mm), c.x, c.y, c.y_error});
      ids.insert(ids.end(), l->ids.begin(), l->ids.end());
    }
    spec.caption = analysis::db::describe_source(reader->path(), ids);
    b += ctx.figures->plot(spec, "why-exponent-collapse",
                           "the avalanche sizes of every platform length, collapsed") +
         "\n\n";
  }
  if (s.complete)
    s.reason = fmt::format(
        "finite-size scaling over {} platform lengths: τ = {}, D = {}; the fit of Fig. 7 would "
        "give m = {} at {:.0f} mm ({} as the paper's {}), ours at {:.0f} mm {} as that",
        samples.size(), value_pm(moments->tau, moments->tau_error, 3),
        value_pm(moments->D, moments->D_error, 3), value_pm(m_expected, expected_paper_error, 3),
        paper_platform_mm, agreement_words(against_paper), paper_size_exponent, reference->mm,
        agreement_words(ours_against_expected));
  return s;
}

}  // namespace sandpile::reproduce
