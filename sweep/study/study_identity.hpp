// A stored study is its name and its content, the runs it expands to in order. Running an
// edited file under a name the store already holds would put two expansions under one name
// (`analyze --study` reads both), so `run` refuses it and says what changed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/store/stored_study.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::sweep {

// A stored run whose parameters the file still has at its position, under the id this build
// gives them: an effect of its scene was revised (engine/effects/effect_list.hpp), or the model
// version changed. `run` moves the study onto the new id and runs it; the stored run stays in
// the file, listed by no study of this name.
struct RenamedRun {
  std::int64_t position = 0;
  std::string stored_id, current_id;
};
std::vector<RenamedRun> renamed_runs(const Study& current, const store::StoredStudy& stored);

// nullopt when `current` expands to the runs stored under its name: the same run ids at the
// same positions (or renamed runs of the same parameters), and the stored text expands to the
// same list. Comments, layout,
// checkpoint_every and snapshots may differ. A stored run that is missing (removed by
// `sandpile forget --run`) is no change: running the study again runs it again. Otherwise a
// message naming the file, the store, what changed and how to go on.
std::optional<std::string> study_change(const Study& current, const store::StoredStudy& stored,
                                        std::string_view database);

}  // namespace sandpile::sweep
