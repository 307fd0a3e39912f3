// `sandpile analyze overlaps RESULTS.sqlite`: how far the grains of each run's last stored pile
// overlap, over all contacts and at the base under the peak, and per parameter set the mean over
// its runs: the fidelity a softer material gives up (studies/accuracy/soft_contacts.toml).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/contact_overlaps.hpp"
#include "analysis/db/db_command.hpp"
#include "analysis/db/db_subcommands.hpp"
#include "analysis/flank_profile.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::analysis::db {
namespace {

using store::Json;

struct RunOverlaps {
  const RunRow* run;
  std::int64_t drop;
  PileOverlaps overlaps;
};

Json stats_json(const OverlapStats& s) {
  return {{"contacts", s.contacts}, {"mean", s.mean}, {"largest", s.largest}};
}

double mean_of(const std::vector<RunOverlaps>& runs, double (*field)(const PileOverlaps&)) {
  double sum = 0;
  for (const auto& r : runs) sum += field(r.overlaps);
  return sum / static_cast<double>(runs.size());
}

void run(const DatabaseOptions& o, const AnalyzeIo& io) {
  Selection selection = open_selection(o, io, "overlaps");
  store::SqliteDb db = store::open_store_read_only(o.database);
  auto last = db.prepare(
      "SELECT \"drop\", state FROM snapshots WHERE run_id = ?1 ORDER BY \"drop\" DESC LIMIT 1");
  std::vector<std::vector<RunOverlaps>> sets;
  Json runs = Json::array(), set_rows = Json::array();
  const auto groups = group_by_parameters(selection.runs);  // the sets point into it
  for (const auto& group : groups) {
    std::vector<RunOverlaps> set;
    for (const auto& r : group) {
      last.reset();
      last.bind_all(std::string_view(r.id));
      if (!last.step()) continue;  // no stored pile
      const PileSnapshot pile = store::decode_snapshot(last.column_blob(1));
      set.push_back({&r, last.column_int(0), pile_overlaps(pile, measurement_bin_width(pile))});
    }
    if (!set.empty()) sets.push_back(std::move(set));
  }
  if (sets.empty())
    cli::fail(io, "overlaps",
              AnalysisError{fmt::format("{}: none of the {} selected runs has a stored pile "
                                        "(the study's `snapshots`)",
                                        o.database, selection.runs.size())});
  if (!o.json) {
    fmt::print(io.out,
               "Overlaps of the last stored pile of each run: {}, δ over the smaller radius of "
               "the pair\nbase: contacts within one grain size of the platform top, in the "
               "middle half of the heap\n",
               o.database);
    fmt::print(io.out, "  {:<12} {:>3} {:>5} {:>5}  {:>8} {:>9} {:>9}  {:>6} {:>9} {:>9}\n", "run",
               "set", "seed", "drop", "contacts", "mean", "largest", "base", "base mean",
               "base max");
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    for (const auto& r : sets[k]) {
      const auto& a = r.overlaps.all;
      const auto& b = r.overlaps.base;
      runs.push_back({{"id", r.run->id},
                      {"set", k},
                      {"seed", r.run->seed},
                      {"drop", r.drop},
                      {"all", stats_json(a)},
                      {"base", stats_json(b)}});
      if (!o.json)
        fmt::print(io.out,
                   "  {:<12} {:>3} {:>5} {:>5}  {:>8} {:>9.2e} {:>9.2e}  {:>6} {:>9.2e} {:>9.2e}\n",
                   r.run->id.substr(0, 12), k, r.run->seed, r.drop, a.contacts, a.mean, a.largest,
                   b.contacts, b.mean, b.largest);
    }
    const auto& set = sets[k];
    const double mean = mean_of(set, [](const PileOverlaps& p) { return p.all.mean; });
    const double largest = mean_of(set, [](const PileOverlaps& p) { return p.all.largest; });
    const double base_mean = mean_of(set, [](const PileOverlaps& p) { return p.base.mean; });
    const double base_max = mean_of(set, [](const PileOverlaps& p) { return p.base.largest; });
    set_rows.push_back({{"set", k},
                        {"params", Json::parse(set.front().run->group_json)},
                        {"runs", set.size()},
                        {"mean", mean},
                        {"largest", largest},
                        {"base_mean", base_mean},
                        {"base_largest", base_max}});
    if (!o.json)
      fmt::print(io.out,
                 "  set {} ({} runs, means): {:>9.2e} {:>9.2e}  base {:>9.2e} {:>9.2e}  {}\n", k,
                 set.size(), mean, largest, base_mean, base_max, set.front().run->group_json);
  }
  const AnalysisIdentity identity{"overlaps", "{}", selection.run_ids()};
  store_and_report(o, io, identity, {{"runs", runs}, {"sets", set_rows}});
}

}  // namespace

void register_overlaps_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<DatabaseOptions>();
  CLI::App* sub = analyze.add_subcommand(
      "overlaps",
      "Contact overlaps of each run's last stored pile, over all contacts and at the base under "
      "the peak, and per parameter set");
  add_selection_options(*sub, *options);  // no plot: the numbers are the result
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::db
