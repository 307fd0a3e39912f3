// What a store holds under a study name: the text last registered and the runs it lists, for
// the comparison that keeps one name from holding two versions of a study (sweep/study/
// study_identity.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/store/sqlite_db.hpp"

namespace sandpile::store {

struct StoredStudy {
  std::string name;
  std::string text;  // studies.study_text
  struct Member {
    std::int64_t position = 0;
    std::string run_id;
    std::string params_json;
  };
  std::vector<Member> members;  // study_runs joined with runs, by position
};

// nullopt when the file has no study of that name. Reads only.
std::optional<StoredStudy> read_stored_study(SqliteDb& db, std::string_view name);

}  // namespace sandpile::store
