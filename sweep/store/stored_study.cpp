#include "sweep/store/stored_study.hpp"

#include "sweep/store/statement.hpp"

namespace sandpile::store {

std::optional<StoredStudy> read_stored_study(SqliteDb& db, std::string_view name) {
  Statement study = db.prepare("SELECT study_text FROM studies WHERE name = ?1");
  study.bind_all(name);
  if (!study.step()) return std::nullopt;
  StoredStudy stored{std::string(name), study.column_text(0), {}};
  Statement members = db.prepare(
      "SELECT sr.position, r.id, r.params_json FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
      "WHERE sr.study = ?1 ORDER BY sr.position, r.id");
  members.bind_all(name);
  while (members.step()) {
    stored.members.push_back(
        {members.column_int(0), members.column_text(1), members.column_text(2)});
  }
  return stored;
}

}  // namespace sandpile::store
