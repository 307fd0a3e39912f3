// The follow-up studies that measure why a row of the report disagrees with the paper (issue
// #34): each a study file under studies/paper/why/ with its committed store, what it decides and
// the summary rows it explains. The report reads this table, computes each study's numbers from
// its store at the current model version and prints a reason only for a study whose runs are
// done; one under way is printed as "under way: k of n runs done". Nothing measured lives here.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/reproduce/figure_registry.hpp"
#include "analysis/reproduce/report_parts.hpp"

namespace sandpile::reproduce {

enum class FollowUpId { integrator_1100, round_1800, steep_300, exponent_size };

struct FollowUpStudy {
  FollowUpId id;
  std::string_view key;           // the stem of both files, e.g. "integrator_1100"
  std::string_view title;         // the question, as the report's heading
  std::string_view decides;       // what it decides, in words
  std::vector<Variant> variants;  // the variants whose rows it explains
  // Further study files (same directory, without ".toml") whose runs go into the same store.
  std::vector<std::string_view> more_study_files = {};
  // Builds the summary rows it explains, by the rows' names (row_names.hpp).
  std::vector<std::string> explains(Variant variant) const;
};

const std::vector<FollowUpStudy>& follow_up_studies();

// studies_dir/why/<key>.toml and why_dir/<key>.sqlite (why_dir defaults to studies_dir/why).
std::filesystem::path follow_up_study_file(const std::filesystem::path& studies_dir,
                                           const FollowUpStudy& study);
std::filesystem::path follow_up_store(const std::filesystem::path& why_dir,
                                      const FollowUpStudy& study);
// The store as the report names it, the same whatever directory it was read from, so that a
// report written from a copy of the stores is the same text.
std::string follow_up_store_name(const FollowUpStudy& study);

// What a follow-up's analysis hands to the report.
struct FollowUpSection {
  FollowUpId id;
  std::string heading;
  std::string body;  // markdown
  std::size_t done = 0, planned = 0;
  bool complete = false;     // every planned run done: its conclusion may be printed as a reason
  bool store_found = false;  // the store exists where it was read
  bool not_run = false;      // no store and nothing to report: the section says how to run it
  std::string reason;        // one sentence for the rows it explains, computed; empty if none
  std::vector<std::string> explains;
};

struct FollowUpContext {
  Variant variant = Variant::medium;
  std::filesystem::path studies_dir;  // studies/paper
  std::filesystem::path why_dir;      // where the stores are read (copies may sit elsewhere)
  // Where a follow-up draws its figures (the report's figures directory); none: no figures.
  const ReproduceContext* figures = nullptr;
};

// Every follow-up of the variant, analysed; an unreadable study file or store gives a section
// saying so.
std::vector<FollowUpSection> reproduce_follow_ups(const FollowUpContext& ctx);

// The line a disagreeing row carries for a follow-up that explains it: its reason when
// complete, "not yet run" without a store, "under way: k of n runs done" otherwise.
std::string follow_up_line(const FollowUpSection& section);

}  // namespace sandpile::reproduce
