// Run ids are 64 hex digits; every command that takes `--run` accepts a unique prefix of one,
// as status and query print them.
#pragma once

#include <string>

namespace sandpile::store {
class SqliteDb;
}

namespace sandpile::cli {

// Throws std::runtime_error naming the file when no run or more than one starts with `prefix`.
std::string resolve_run(store::SqliteDb& db, const std::string& prefix);

}  // namespace sandpile::cli
