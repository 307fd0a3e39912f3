// What every follow-up's analysis starts from: its study file as this build expands it (a run of
// another model version or effect revision has another id) and its store opened read-only, or
// the section that says why either cannot be read.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <variant>

#include "analysis/db/results_reader.hpp"
#include "analysis/reproduce/follow_up_registry.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {

struct FollowUpSource {
  sweep::Study plan;
  std::optional<analysis::db::ResultsReader> reader;
};

std::variant<FollowUpSource, FollowUpSection> open_follow_up(const FollowUpContext& ctx,
                                                             const FollowUpStudy& study);

// A section with no numbers: the study and store named, and why nothing is reported.
FollowUpSection follow_up_unavailable(const FollowUpStudy& study, std::size_t planned,
                                      const std::string& why);

// The section of a follow-up whose store does not exist yet: "Not yet run:" with the study files
// and the commands that run them, and no number.
FollowUpSection follow_up_not_run(const FollowUpStudy& study);

}  // namespace sandpile::reproduce
