// `sandpile forget`: removing a study or a run from a store, with every row that belongs to
// it, in one transaction; and the plan of what that removes, read without writing, for the
// confirmation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/timestamps.hpp"

namespace sandpile::store {

struct ForgetTarget {
  enum class Kind { study, run };
  Kind kind = Kind::study;
  std::string name;  // a study name, or a full run id
};

struct ForgetPlan {
  std::vector<std::string> studies;  // rows of `studies` removed
  std::vector<std::string> runs;     // runs removed with all their rows
  std::vector<std::string> shared;   // the study's runs that another study also lists: kept
  std::vector<std::string> busy;     // runs to remove that a live process holds: refused
  std::int64_t drops = 0, results = 0, checkpoints = 0, snapshots = 0, analyses = 0;
};

// A study loses its `studies` row, its membership rows and the runs no other study lists; a
// run leaves every study. Analyses cached over a removed run go too. Throws StoreError when
// the study or run does not exist. Reads only.
ForgetPlan plan_forget(SqliteDb& db, const ForgetTarget& target, Clock::time_point now);

// Plans and removes under one write transaction. Throws StoreError, writing nothing, when a
// run to remove is running under a lease that has not expired.
ForgetPlan forget(SqliteDb& db, const ForgetTarget& target, Clock::time_point now = Clock::now());

}  // namespace sandpile::store
