// The round-grain follow-up: Φ and the capped drops per window of each pile of the store.
#include "analysis/reproduce/why_round.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "analysis/few_seeds.hpp"
#include "analysis/reproduce/follow_up_source.hpp"
#include "analysis/reproduce/report_parts.hpp"

namespace sandpile::reproduce {
namespace {

// Windows of this many drops: the paper's Fig. 3 reads Φ every few hundred grains.
constexpr std::size_t window_drops = 200;

struct Window {
  double phi_deg = 0;
  std::int64_t capped = 0, drops = 0;
};

std::vector<Window> windows_of(const std::vector<double>& slope,
                               const std::vector<std::int64_t>& settled) {
  std::vector<Window> out;
  for (std::size_t lo = 0; lo + window_drops <= slope.size(); lo += window_drops) {
    Window w;
    for (std::size_t k = lo; k < lo + window_drops; ++k) {
      w.phi_deg += slope[k];
      w.capped += settled[k] == 0;
    }
    w.phi_deg /= static_cast<double>(window_drops);
    w.drops = static_cast<std::int64_t>(window_drops);
    out.push_back(w);
  }
  return out;
}

}  // namespace

FollowUpSection reproduce_why_round(const FollowUpContext& ctx, const FollowUpStudy& study) {
  auto opened = open_follow_up(ctx, study);
  if (auto* unavailable = std::get_if<FollowUpSection>(&opened)) return std::move(*unavailable);
  auto& [plan, reader] = std::get<FollowUpSource>(opened);
  std::map<std::string, std::int64_t> planned;  // this build's ids: another version's differ
  for (const auto& r : plan.runs) planned[r.id] = static_cast<std::int64_t>(r.seed);
  auto rows = reader->select_runs({plan.name, {}});

  std::map<std::int64_t, std::vector<Window>> by_seed;
  if (rows)
    for (const auto& r : *rows) {
      if (!planned.contains(r.id)) continue;
      auto slope = reader->real_column(r.id, "slope_deg");
      auto settled = reader->integer_column(r.id, "settled");
      if (!slope || !settled || slope->size() != settled->size()) continue;
      by_seed[r.seed] = windows_of(*slope, *settled);
    }

  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.store_found = true;
  s.done = by_seed.size();
  s.planned = plan.runs.size();
  s.complete = s.done == s.planned && s.planned > 0;
  std::size_t columns = 0;
  for (const auto& [seed, w] : by_seed) columns = std::max(columns, w.size());
  std::string& b = s.body;
  b = fmt::format(
      "Study `studies/paper/why/{}.toml`, store `{}`: it decides {}. {} of {} runs done. Per "
      "pile and window of {} drops: Φ (Eq. 13, mean over the window) and, in brackets, the drops "
      "of the window that ran to the time cap (a pile not at rest).\n\n",
      study.key, follow_up_store_name(study), study.decides, s.done, s.planned, window_drops);
  if (columns == 0) {
    b += "No run is done yet.\n\n";
    return s;
  }
  b += "| seed |";
  for (std::size_t c = 0; c < columns; ++c)
    b += fmt::format(" {}–{} |", c * window_drops + 1, (c + 1) * window_drops);
  b += "\n|---|";
  for (std::size_t c = 0; c < columns; ++c) b += "---|";
  b += "\n";
  std::vector<double> last;
  std::int64_t capped_last = 0, drops_last = 0;
  for (const auto& [seed, windows] : by_seed) {
    b += fmt::format("| {} |", seed);
    for (const auto& w : windows) b += fmt::format(" {:.1f}° ({}) |", w.phi_deg, w.capped);
    b += "\n";
    if (windows.size() == columns) {
      last.push_back(windows.back().phi_deg);
      capped_last += windows.back().capped;
      drops_last += windows.back().drops;
    }
  }
  const std::string window =
      fmt::format("drops {}–{}", (columns - 1) * window_drops + 1, columns * window_drops);
  if (last.size() >= 2) {
    const auto sample = analysis::sample_of(last);
    b += fmt::format(
        "\nΦ over {} across the {} piles: {}, 95 % {} (t on {} dof); one pile falls in {}. "
        "{} of their {} drops there ran to the cap.\n\n",
        window, sample.n, value_pm(sample.mean, sample.error, 2, "°"),
        interval_text(sample.ci95, 2), sample.n - 1, interval_text(sample.prediction95, 2),
        capped_last, drops_last);
    if (s.complete)
      s.reason = fmt::format("round grains at N = {}: Φ over {} = {}, {} of {} drops at the cap",
                             columns * window_drops, window,
                             value_pm(sample.mean, sample.error, 2, "°"), capped_last, drops_last);
  } else {
    b += "\n";
  }
  return s;
}

}  // namespace sandpile::reproduce
