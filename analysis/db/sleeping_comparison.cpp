#include "analysis/db/sleeping_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "analysis/db/slope_statistics.hpp"

namespace sandpile::analysis::db {
Result<PileSummary> summarise_pile(ResultsReader& reader, const RunRow& row, double transient,
                                   std::int64_t tail_size) {
  PileSummary p;
  p.run = row;
  std::vector<double> drop, phi, phi_fit, wall;
  for (auto [column, target] : {std::pair{"drop", &drop},
                                {"slope_deg", &phi},
                                {"slope_fit_deg", &phi_fit},
                                {"wall_s", &wall}}) {
    auto values = reader.real_column(row.id, column);
    if (!values) return values.error();
    *target = std::move(*values);
  }
  auto sizes = reader.integer_column(row.id, "avalanche_size");
  if (!sizes) return sizes.error();
  auto settled = reader.integer_column(row.id, "settled");
  if (!settled) return settled.error();
  p.drops = drop.size();
  if (p.drops == 0)
    return AnalysisError{fmt::format("{}: run {} has no drops", reader.path().string(), row.id)};
  p.phi_deg = analyse_slope_series(drop, phi, transient).mean;
  p.phi_fit_deg = analyse_slope_series(drop, phi_fit, transient).mean;
  p.sizes = std::move(*sizes);
  p.mean_size = std::accumulate(p.sizes.begin(), p.sizes.end(), 0.0) / double(p.drops);
  p.largest = *std::max_element(p.sizes.begin(), p.sizes.end());
  p.tail = static_cast<std::size_t>(std::count_if(p.sizes.begin(), p.sizes.end(),
                                                  [&](std::int64_t n) { return n >= tail_size; }));
  p.unsettled = static_cast<std::size_t>(std::count(settled->begin(), settled->end(), 0));
  p.wall_s = std::accumulate(wall.begin(), wall.end(), 0.0);
  return p;
}

namespace {

std::vector<double> values(const PileSet& set, double PileSummary::*field) {
  std::vector<double> v;
  for (const auto& p : set.piles) v.push_back(p.*field);
  return v;
}

// Welch needs two piles a side, and finite means: a pile too short for its transient has none.
std::optional<MeanDifference> difference(const PileSet& a, const PileSet& b,
                                         double PileSummary::*field) {
  const auto va = values(a, field), vb = values(b, field);
  const auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  if (va.size() < 2 || vb.size() < 2 || !finite(va) || !finite(vb)) return std::nullopt;
  return welch_difference(va, vb);
}

std::vector<std::int64_t> pooled_sizes(const PileSet& set) {
  std::vector<std::int64_t> all;
  for (const auto& p : set.piles) all.insert(all.end(), p.sizes.begin(), p.sizes.end());
  return all;
}

SetComparison compare(const SleepingComparison& c, std::size_t set, std::size_t reference) {
  const PileSet& s = c.sets[set];
  const PileSet& r = c.sets[reference];
  SetComparison out;
  out.set = set, out.reference = reference;
  out.phi = difference(s, r, &PileSummary::phi_deg);
  out.phi_fit = difference(s, r, &PileSummary::phi_fit_deg);
  out.mean_size = difference(s, r, &PileSummary::mean_size);
  out.tail_p_value = rate_ratio_p_value(s.total(&PileSummary::tail), s.drops(),
                                        r.total(&PileSummary::tail), r.drops());
  out.sizes = ks_two_sample(pooled_sizes(s), pooled_sizes(r));
  const double wall = s.mean(&PileSummary::wall_s);
  out.speed_up = wall > 0 ? r.mean(&PileSummary::wall_s) / wall : 0;
  return out;
}

std::string describe(const RunRow& r) {
  return fmt::format("{} L/r = {:g}, {} grains", r.model, r.l_over_r, r.grains);
}

}  // namespace

double PileSet::mean(double PileSummary::*field) const {
  double sum = 0;
  for (const auto& p : piles) sum += p.*field;
  return sum / double(piles.size());
}

std::size_t PileSet::total(std::size_t PileSummary::*field) const {
  std::size_t sum = 0;
  for (const auto& p : piles) sum += p.*field;
  return sum;
}

std::size_t PileSet::drops() const {
  return total(&PileSummary::drops);
}

Result<SleepingComparison> compare_sleeping(const std::vector<SourceRuns>& sources,
                                            double transient_fraction, std::int64_t tail_size) {
  SleepingComparison c;
  c.transient_fraction = transient_fraction;
  // A pile is its parameters and seed: the same pile under another run id (another model
  // version, another database) is one pile, not two.
  std::vector<RunRow> rows;
  std::map<std::string, ResultsReader*> reader_of;  // by run id
  std::set<std::string> piles;
  for (const auto& source : sources)
    for (const auto& row : source.runs)
      if (piles.insert(fmt::format("{}#{}", row.group_json, row.seed)).second) {
        rows.push_back(row);
        reader_of[row.id] = source.reader;
      }
  for (const auto& group : group_by_parameters(rows)) {
    PileSet set;
    set.sleeping = group.front().sleeping;
    set.tail_size =
        tail_size > 0 ? tail_size : std::max<std::int64_t>(1, group.front().grains / 10);
    for (const auto& row : group) {
      auto pile = summarise_pile(*reader_of.at(row.id), row, transient_fraction, set.tail_size);
      if (!pile) return pile.error();
      set.piles.push_back(std::move(*pile));
    }
    c.sets.push_back(std::move(set));
  }
  for (std::size_t k = 0; k < c.sets.size(); ++k) {
    if (!c.sets[k].sleeping) continue;
    const std::string& key = c.sets[k].first().without_sleeping;
    std::vector<std::size_t> matches;
    for (std::size_t j = 0; j < c.sets.size(); ++j)
      if (!c.sets[j].sleeping && c.sets[j].first().without_sleeping == key) matches.push_back(j);
    if (matches.size() != 1)
      return AnalysisError{fmt::format(
          "set {} ({}, with sleeping) has {} sets without sleeping with the same parameters; "
          "expected one (give its database with --reference)",
          k, describe(c.sets[k].first()), matches.size())};
    c.comparisons.push_back(compare(c, k, matches.front()));
  }
  if (c.comparisons.empty())
    return AnalysisError{"none of the selected runs has the sleeping effect"};
  return c;
}

}  // namespace sandpile::analysis::db
