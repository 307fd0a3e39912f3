// The SQL of `analyze accuracy`. Parameters are flattened by SQLite's json_tree, so nothing
// here knows the scene's keys. json_tree quotes keys that are not plain identifiers
// ("steps_per_contact"); the quotes are dropped. Array elements lose their index (an effect list
// is a set).
#include "analysis/db/accuracy_source.hpp"

#include <fmt/format.h>

#include "sweep/store/schema.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"
#include "sweep/store/store_error.hpp"

namespace sandpile::analysis::db {

Result<std::vector<std::string>> studies_with_done_runs(const std::filesystem::path& database) {
  try {
    store::SqliteDb db = store::open_store_read_only(database);
    store::Statement s = db.prepare(
        "SELECT DISTINCT sr.study FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
        "WHERE r.status = 'done' ORDER BY sr.study");
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.column_text(0));
    return names;
  } catch (const store::StoreError& e) {
    return AnalysisError{fmt::format("{}: {}", database.string(), e.what())};
  }
}

Result<std::vector<AccuracyRun>> load_accuracy_runs(const std::filesystem::path& database,
                                                    const std::vector<RunRow>& runs) {
  try {
    store::SqliteDb db = store::open_store_read_only(database);
    store::Statement leaves = db.prepare(
        "SELECT replace(substr(t.fullkey, 3), '\"', ''), t.value, t.fullkey LIKE '%]' "
        "FROM runs r, "
        "json_tree(r.params_json) t WHERE r.id = ?1 AND t.type NOT IN ('object', 'array') "
        "AND t.fullkey NOT IN ('$.scene.seed', '$.seed')");
    store::Statement wall = db.prepare("SELECT wall_s FROM runs WHERE id = ?1");
    store::Statement results = db.prepare("SELECT name, value FROM results WHERE run_id = ?1");
    store::Statement snapshots =
        db.prepare("SELECT state FROM snapshots WHERE run_id = ?1 ORDER BY \"drop\"");
    std::vector<AccuracyRun> out;
    for (const RunRow& row : runs) {
      AccuracyRun run;
      run.id = row.id, run.seed = row.seed, run.grains = row.grains;
      leaves.reset();
      leaves.bind_all(row.id);
      while (leaves.step()) {
        std::string key = leaves.column_text(0);
        if (leaves.column_int(2) != 0) key = key.substr(0, key.rfind('[')) + "[]";
        run.params.emplace(std::move(key), leaves.column_text(1));
      }
      wall.reset();
      wall.bind_all(row.id);
      if (wall.step()) run.wall_s = wall.column_double(0);
      results.reset();
      results.bind_all(row.id);
      while (results.step()) run.results[results.column_text(0)] = results.column_double(1);
      if (run.grains == 0) {
        snapshots.reset();
        snapshots.bind_all(row.id);
        while (snapshots.step()) {
          const PileSnapshot s = store::decode_snapshot(snapshots.column_blob(0));
          run.samples.push_back({s.time_s, s.x_m, s.y_m});
        }
      }
      out.push_back(std::move(run));
    }
    return out;
  } catch (const store::StoreError& e) {
    return AnalysisError{fmt::format("{}: {}", database.string(), e.what())};
  }
}

}  // namespace sandpile::analysis::db
