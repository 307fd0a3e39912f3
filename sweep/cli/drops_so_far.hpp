// The drop records of one run so far, for `sandpile status --run`. The drops table gets a
// run's rows only when the run ends, in one transaction; until then they travel in its latest
// checkpoint, and a run of hours (an 1100-grain pile) can be followed from there.
#pragma once

#include <cstdint>
#include <string>

#include "sweep/store/query.hpp"

namespace sandpile::store {
class SqliteDb;
}

namespace sandpile::cli {

struct DropsSoFar {
  std::string status;            // the run's status in the store
  std::int64_t planned = 0;      // drops the run makes in all (its grain count)
  bool from_checkpoint = false;  // false: the stored rows of a finished run
  store::QueryResult records;    // sandpile::drop_columns, in drop order
};

// Throws std::runtime_error naming the file and the run when it has no drops yet.
DropsSoFar drops_so_far(store::SqliteDb& db, const std::string& run_id);

}  // namespace sandpile::cli
