#include "analysis/reproduce/pile_size_effect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/flank_profile.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::reproduce {
namespace {

// Stretches of the half-base, outward from the axis, and the middle that leaves out the top
// and the toe as the engine's flank fit does (MeasureParams: 0.2 and 0.2).
constexpr std::array<double, 6> edges{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
constexpr std::array<double, 2> middle{0.2, 0.8};

struct MeanError {
  double mean = std::nan(""), error = std::nan("");
  int n = 0;
};

MeanError mean_error(const std::vector<double>& values) {
  MeanError m;
  double sum = 0, sum2 = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, sum2 += v * v, ++m.n;
  if (m.n == 0) return m;
  m.mean = sum / m.n;
  if (m.n > 1) m.error = std::sqrt(std::max(0.0, (sum2 - m.n * m.mean * m.mean) / (m.n - 1)) / m.n);
  return m;
}

std::string model_name(const std::string& model) {
  return model == "disk" ? "round grains" : "composite grains";
}

// One value per run: the mean of its two halves (the halves of one pile are not independent).
double both_halves(double left, double right) {
  return std::isfinite(left) && std::isfinite(right) ? 0.5 * (left + right) : std::nan("");
}

// One stored pile: its angle per stretch, the middle last (NaN where a stretch is too short).
struct PileFlank {
  std::string run, model;
  std::int64_t drop;
  std::vector<double> angles;
};

std::vector<PileFlank> flanks_of(store::SqliteDb& db,
                                 const std::vector<analysis::db::RunRow>& runs) {
  std::vector<PileFlank> flanks;
  auto q = db.prepare("SELECT \"drop\", state FROM snapshots WHERE run_id = ?1 ORDER BY \"drop\"");
  for (const auto& run : runs) {
    q.reset();
    q.bind_all(std::string_view(run.id));
    while (q.step()) {
      const PileSnapshot pile = store::decode_snapshot(q.column_blob(1));
      const double bin = analysis::measurement_bin_width(pile);
      if (!std::isfinite(bin)) continue;
      const SurfaceProfile profile = surface_profile(pile, bin);
      const auto by_stretch = analysis::flank_pieces(profile, edges);
      const auto mid = analysis::flank_pieces(profile, middle);
      PileFlank f{run.id, run.model, q.column_int(0), {}};
      for (std::size_t i = 0; i + 1 < edges.size(); ++i)
        f.angles.push_back(both_halves(by_stretch.left_deg[i], by_stretch.right_deg[i]));
      f.angles.push_back(both_halves(mid.left_deg[0], mid.right_deg[0]));
      flanks.push_back(std::move(f));
    }
  }
  return flanks;
}

// The middle of the composite flanks of piles of from … to grains: each run's mean over its
// snapshots in that range, then over runs (the snapshots of one run are one pile growing).
MeanError composite_middle(const std::vector<PileFlank>& flanks, std::int64_t from,
                           std::int64_t to) {
  std::map<std::string, std::vector<double>> by_run;
  for (const auto& f : flanks)
    if (f.model != "disk" && f.drop >= from && f.drop <= to)
      by_run[f.run].push_back(f.angles.back());
  std::vector<double> per_run;
  for (const auto& [run, values] : by_run) per_run.push_back(mean_error(values).mean);
  return mean_error(per_run);
}

struct Drop {
  std::int64_t drop, avalanche;
  double slope_deg, d_slope_deg;
};

std::vector<Drop> drops_of(store::SqliteDb& db, const std::string& run) {
  auto q = db.prepare(
      "SELECT \"drop\", avalanche_size, slope_deg, d_slope_deg FROM drops WHERE run_id = ?1 "
      "ORDER BY \"drop\"");
  q.bind_all(std::string_view(run));
  std::vector<Drop> drops;
  while (q.step())
    drops.push_back({q.column_int(0), q.column_int(1), q.column_double(2), q.column_double(3)});
  return drops;
}

struct Windows {
  std::string table;
  int threshold = 0;
  MeanError large_change, other_change;   // dΦ per drop, over drops, pooled over runs
  std::vector<std::int64_t> first_large;  // per run, 0 when none
};

// Per window of drops: Φ (mean over runs of each run's window mean), the large avalanches and
// the largest one, over the runs of one model and size.
Windows windows_of(store::SqliteDb& db, const std::vector<const analysis::db::RunRow*>& runs) {
  Windows w;
  const std::int64_t grains = runs.front()->grains;
  const int window = w.threshold = tenth_of(grains);
  const auto count = static_cast<std::size_t>((grains + window - 1) / window);
  std::vector<std::vector<double>> phi(count);
  std::vector<std::int64_t> large(count, 0), largest(count, 0);
  std::vector<double> large_changes, other_changes;
  for (const auto* run : runs) {
    std::vector<double> sum(count, 0);
    std::vector<int> n(count, 0);
    std::int64_t first = 0;
    for (const auto& d : drops_of(db, run->id)) {
      const auto k = static_cast<std::size_t>((d.drop - 1) / window);
      if (k >= count) continue;
      if (std::isfinite(d.slope_deg)) sum[k] += d.slope_deg, ++n[k];
      largest[k] = std::max(largest[k], d.avalanche);
      const bool is_large = d.avalanche >= w.threshold;
      if (is_large) ++large[k];
      if (is_large && first == 0) first = d.drop;
      if (d.drop > 1 && std::isfinite(d.d_slope_deg))
        (is_large ? large_changes : other_changes).push_back(d.d_slope_deg);
    }
    for (std::size_t k = 0; k < count; ++k)
      if (n[k] > 0) phi[k].push_back(sum[k] / n[k]);
    w.first_large.push_back(first);
  }
  w.large_change = mean_error(large_changes);
  w.other_change = mean_error(other_changes);
  w.table = fmt::format(
      "| drops | runs | Φ Eq. 13 [deg] | avalanches of ≥ {} grains | largest N_A |\n"
      "|---|---|---|---|---|\n",
      w.threshold);
  for (std::size_t k = 0; k < count; ++k) {
    const MeanError m = mean_error(phi[k]);
    if (m.n == 0) continue;
    const auto from = static_cast<std::int64_t>(k) * window + 1;
    w.table += fmt::format("| {}–{} | {} | {} | {} | {} |\n", from,
                           std::min<std::int64_t>(from + window - 1, grains), m.n,
                           value_pm(m.mean, m.error, 2), large[k], largest[k]);
  }
  return w;
}

std::string stretch_header() {
  std::string h = "| model | N | runs |", rule = "|---|---|---|";
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    h += fmt::format(" {:.1f}–{:.1f} |", edges[i], edges[i + 1]), rule += "---|";
  h += fmt::format(" middle {:.1f}–{:.1f} |\n", middle[0], middle[1]);
  return h + rule + "---|\n";
}

std::string first_large_text(const std::vector<std::int64_t>& first) {
  std::string text;
  for (auto d : first) text += (text.empty() ? "" : ", ") + (d > 0 ? fmt::format("{}", d) : "none");
  return text;
}

}  // namespace

int tenth_of(std::int64_t grains) {
  int best = 1;
  for (int v : {1, 2, 5, 10, 20, 25, 50, 100, 200, 500})
    if (v * 10 <= grains) best = v;
  return best;
}

SizeEffect pile_size_effect(const ReproduceContext& ctx,
                            const std::vector<analysis::db::RunRow>& runs, int small, int large) {
  SizeEffect out;
  store::SqliteDb db = store::open_store_read_only(ctx.database);
  const std::vector<PileFlank> flanks = flanks_of(db, runs);
  out.markdown =
      "### Why a smaller pile is steeper\n\nThe flank of each stored pile (the runs' snapshots) "
      "stretch by stretch: a straight line through h(x) over each fifth of the half-base, from "
      "the drop axis (0) to the toe (1), and over the middle that the flank fit uses; the mean "
      "of a pile's two halves, then mean ± standard error over runs. A pile that is flatter "
      "everywhere differs in every stretch; one with a longer toe or a rounder top only at the "
      "ends.\n\n";
  if (flanks.empty()) {
    out.markdown += "No snapshots of these runs in the database.\n\n";
  } else {
    std::map<std::pair<std::string, std::int64_t>, std::vector<std::vector<double>>> table;
    for (const auto& f : flanks) {
      auto& slot = table[{f.model, f.drop}];
      slot.resize(f.angles.size());
      for (std::size_t i = 0; i < f.angles.size(); ++i) slot[i].push_back(f.angles[i]);
    }
    out.markdown += stretch_header();
    for (const auto& [key, stretches] : table) {
      out.markdown += fmt::format("| {} | {} | {} |", model_name(key.first), key.second,
                                  mean_error(stretches.back()).n);
      for (const auto& values : stretches) {
        const MeanError m = mean_error(values);
        out.markdown += fmt::format(" {} |", value_pm(m.mean, m.error, 1));
      }
      out.markdown += "\n";
    }
    out.markdown += "\n";
  }

  // The runs of each model at their largest size: the piles the windows follow as they grow.
  std::map<std::string, std::vector<const analysis::db::RunRow*>> grown;
  for (const auto& r : runs) {
    auto& list = grown[r.model];
    if (!list.empty() && list.front()->grains != r.grains) {
      if (list.front()->grains > r.grains) continue;
      list.clear();
    }
    list.push_back(&r);
  }
  out.markdown +=
      "The growing piles window by window: Φ, and the avalanches of at least a tenth of the "
      "final pile's grains. dΦ below is the change of Φ in one drop (`d_slope_deg`). What else "
      "might make the piles differ from the paper's is measured, where it is, by the follow-up "
      "studies at the end of this report.\n\n";
  std::string avalanche_why;
  for (const auto& [model, list] : grown) {
    const Windows w = windows_of(db, list);
    out.markdown += fmt::format(
        "{}, {} grains: a drop with an avalanche of ≥ {} grains changes Φ by {}° on average, "
        "the others by {}°; the first such avalanche of each run came at drop {}.\n\n{}\n",
        model_name(model), list.front()->grains, w.threshold,
        value_pm(w.large_change.mean, w.large_change.error, 2),
        value_pm(w.other_change.mean, w.other_change.error, 3), first_large_text(w.first_large),
        w.table);
    if (model != "disk")
      avalanche_why = fmt::format(
          "avalanches of ≥ {} grains, which change Φ by {} each (the other drops by {}), "
          "first came at drops {}",
          w.threshold, value_pm(w.large_change.mean, w.large_change.error, 2, "°"),
          value_pm(w.other_change.mean, w.other_change.error, 3, "°"),
          first_large_text(w.first_large));
  }

  // One snapshot is one moment of a pile whose slope swings by degrees between avalanches:
  // the small piles pool each run's snapshots from half to one and a half times their size.
  const MeanError a = composite_middle(flanks, small / 2, small + small / 2);
  const MeanError b = composite_middle(flanks, large, large);
  if (a.n > 1 && b.n > 1) {
    const double d = a.mean - b.mean, e = std::hypot(a.error, b.error);
    const std::string values = fmt::format(
        "{} in piles of {}–{} grains against {} at N = {}", value_pm(a.mean, a.error, 1, "°"),
        small / 2, small + small / 2, value_pm(b.mean, b.error, 1, "°"), large);
    const std::string flank =
        d > 2 * e    ? "the flank itself is steeper in the smaller piles, not only its top or toe"
        : d < -2 * e ? "the flank itself is flatter in the smaller piles"
                     : "the middles of the flanks do not differ at 2σ, so the flank itself is "
                       "not shown to differ";
    out.why = fmt::format("why: {} (the middle of the flank, {}){}", flank, values,
                          avalanche_why.empty() ? "" : "; " + avalanche_why);
    out.markdown += fmt::format("In short, {}.\n\n", out.why.substr(5));
  }
  return out;
}

}  // namespace sandpile::reproduce
