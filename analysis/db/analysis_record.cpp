// The key hashes with the study module's SHA-256, the same hash that names runs.
#include "analysis/db/analysis_record.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "sweep/store/json_dump.hpp"
#include "sweep/store/read_only_location.hpp"
#include "sweep/store/result_store.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"
#include "sweep/store/store_error.hpp"
#include "sweep/study/sha256.hpp"

namespace sandpile::analysis::db {

std::string analysis_key(const AnalysisIdentity& identity) {
  std::string text = identity.analysis;
  text += '\0';
  text += identity.options_json;
  for (const auto& id : identity.run_ids) {
    text += '\0';
    text += id;
  }
  return sweep::sha256_hex(text);
}

Result<SaveOutcome> save_analysis_result(const std::filesystem::path& database,
                                         const AnalysisIdentity& identity,
                                         const std::string& result_json) {
  const std::string key = analysis_key(identity);
  const std::string run_ids = store::dump_json(store::Json(identity.run_ids));
  try {
    {
      store::SqliteDb reader = store::open_store_read_only(database);
      store::Statement s = reader.prepare(
          "SELECT analysis, options_json, run_ids_json, result_json FROM analyses WHERE key = ?1");
      s.bind_all(key);
      if (s.step() && s.column_text(0) == identity.analysis &&
          s.column_text(1) == identity.options_json && s.column_text(2) == run_ids &&
          s.column_text(3) == result_json)
        return SaveOutcome::unchanged;
    }
    if (::access(database.c_str(), W_OK) != 0 ||
        store::read_access(database) == store::ReadAccess::immutable) {
      return SaveOutcome::read_only;
    }
    store::ResultStore store(database);
    store.save_analysis({key, identity.analysis, identity.options_json, run_ids, result_json});
    return SaveOutcome::stored;
  } catch (const store::StoreError& e) {
    return AnalysisError{fmt::format("storing the {} analysis: {}", identity.analysis, e.what())};
  }
}

std::string describe_source(const std::filesystem::path& database,
                            const std::vector<std::string>& run_ids) {
  constexpr std::size_t shown = 4;
  std::string ids;
  for (std::size_t i = 0; i < run_ids.size() && i < shown; ++i)
    ids += fmt::format("{}{}", i ? ", " : "", run_ids[i].substr(0, 8));
  if (run_ids.size() > shown) ids += fmt::format(", … {} more", run_ids.size() - shown);
  return fmt::format("data: {}, {} run{} ({})", database.filename().string(), run_ids.size(),
                     run_ids.size() == 1 ? "" : "s", ids);
}

}  // namespace sandpile::analysis::db
