#include "sweep/cli/resolve_run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::cli {

std::string resolve_run(store::SqliteDb& db, const std::string& prefix) {
  store::Statement select =
      db.prepare("SELECT id FROM runs WHERE substr(id, 1, length(?1)) = ?1 ORDER BY id LIMIT 6");
  select.bind_all(std::string_view(prefix));
  std::vector<std::string> ids;
  while (select.step()) ids.push_back(select.column_text(0));
  if (ids.empty()) {
    throw std::runtime_error(fmt::format("{}: no run id starts with '{}'", db.path(), prefix));
  }
  if (ids.size() > 1) {
    throw std::runtime_error(fmt::format(
        "{}: run id prefix '{}' is ambiguous: {}{}", db.path(), prefix,
        fmt::join(ids.begin(), ids.begin() + std::min<std::ptrdiff_t>(5, std::ssize(ids)), ", "),
        ids.size() > 5 ? ", ..." : ""));
  }
  return ids.front();
}

}  // namespace sandpile::cli
