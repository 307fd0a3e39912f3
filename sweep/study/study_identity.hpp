// A stored study is its name and its content, the runs it expands to in order. Running an
// edited file under a name the store already holds would put two expansions under one name
// (`analyze --study` reads both), so `run` refuses it and says what changed.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sweep/store/stored_study.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::sweep {

// nullopt when `current` expands to the runs stored under its name: the same run ids at the
// same positions, and the stored text expands to the same list. Comments, layout,
// checkpoint_every and snapshots may differ. A stored run that is missing (removed by
// `sandpile forget --run`) is no change: running the study again runs it again. Otherwise a
// message naming the file, the store, what changed and how to go on.
std::optional<std::string> study_change(const Study& current, const store::StoredStudy& stored,
                                        std::string_view database);

}  // namespace sandpile::sweep
