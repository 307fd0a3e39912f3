// Does sleeping change the pile? Piles grown with sleeping against the same piles without it
// (issue 6): per pile the time-averaged slope, the flank fit, the avalanche sizes and the cost;
// per parameter set with sleeping, its difference from the matching set without, with the
// seed-to-seed spread as the error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/db/results_reader.hpp"
#include "analysis/result.hpp"
#include "analysis/two_sample.hpp"

namespace sandpile::analysis::db {

struct PileSummary {
  RunRow run;
  std::size_t drops = 0;
  double phi_deg = 0;               // mean slope_deg after the transient
  double phi_fit_deg = 0;           // mean slope_fit_deg after the transient
  std::vector<std::int64_t> sizes;  // N_A of every drop, transient included: the two arms grow
                                    // by the same protocol, so their early drops compare too
  double mean_size = 0;
  std::int64_t largest = 0;
  std::size_t tail = 0;       // drops with N_A >= the tail size
  std::size_t unsettled = 0;  // drops that reached their time cap
  double wall_s = 0;          // Σ of the drops' wall times
};

// One pile of the store: Φ and the flank fit after the first transient share of its drops, its
// avalanche sizes and their tail of N_A >= tail_size, its unsettled drops and cost. Also what
// other pile-by-pile comparisons (the integrator follow-up) start from.
Result<PileSummary> summarise_pile(ResultsReader& reader, const RunRow& row, double transient,
                                   std::int64_t tail_size);

// The piles of one parameter set (group_by_parameters), in order of appearance.
struct PileSet {
  std::vector<PileSummary> piles;
  bool sleeping = false;
  std::int64_t tail_size = 0;  // the N_A that counts as a large avalanche
  const RunRow& first() const { return piles.front().run; }
  double mean(double PileSummary::*field) const;
  std::size_t total(std::size_t PileSummary::*field) const;
  std::size_t drops() const;
};

// One set with sleeping against the set without it whose parameters are otherwise the same
// (RunRow::without_sleeping). The mean differences need two piles on each side.
struct SetComparison {
  std::size_t set = 0, reference = 0;  // indices into SleepingComparison::sets
  std::optional<MeanDifference> phi, phi_fit, mean_size;
  double tail_p_value = 1;  // rate_ratio_p_value on the pooled tail counts
  KsTest sizes{};           // pooled drops of each side
  double speed_up = 0;      // mean wall time per pile without sleeping / with
};

struct SleepingComparison {
  double transient_fraction = 0.5;
  std::vector<PileSet> sets;  // parameter sets, in order of first appearance
  std::vector<SetComparison> comparisons;
};

// tail_size 0: a tenth of each set's grain count. The runs may come from several readers (the
// piles without sleeping do not depend on the model version of the sleeping ones, and are
// expensive, so they may sit in another database). Runs with the same parameters and seed are
// one pile, whatever their ids; the first source's counts. An error says which set has no
// reference, or that no set has sleeping.
struct SourceRuns {
  ResultsReader* reader;
  std::vector<RunRow> runs;
};
Result<SleepingComparison> compare_sleeping(const std::vector<SourceRuns>& sources,
                                            double transient_fraction, std::int64_t tail_size);

}  // namespace sandpile::analysis::db
