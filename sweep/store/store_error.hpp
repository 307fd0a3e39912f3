// The one exception type of the result store. Every message names the database file and
// what went wrong, so a user reading it on a cluster log knows which shard to look at.
#pragma once

#include <stdexcept>

namespace sandpile::store {

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A write refused because this process no longer holds the run's lease (another process took
// it over after a stall): the run is someone else's now, which is no failure of the file. Any
// other StoreError during a run is the file's own (disk full, a table missing) and ends the run.
class LeaseLost : public StoreError {
 public:
  using StoreError::StoreError;
};

}  // namespace sandpile::store
