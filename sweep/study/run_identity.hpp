// What names a run: the hash of its canonical parameters and of the model version, so that a
// run keeps its id across study files and edits, and a change of the model renames every run.
#pragma once

#include <string>
#include <string_view>

namespace sandpile::sweep {

// SANDPILE_MODEL_VERSION of the top-level CMakeLists.txt, as text.
std::string_view model_version();

// The version a run of this effect set is named with: the model version, followed by the
// effects whose revision is above 1 (engine/effects/effect_list.hpp), so that a mended effect
// renames only the runs of scenes that use it.
std::string model_version_of(unsigned effects);

// 32 lower-case hex digits: the first 128 bits of SHA-256 over the model version and
// params_json.
std::string run_id(std::string_view params_json, std::string_view version = model_version());

}  // namespace sandpile::sweep
