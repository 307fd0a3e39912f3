// Scene files (TOML) into SceneConfig. Every key is checked: unknown keys, wrong types and
// out-of-range values are refused with the file, line, key and what was expected
// (SceneError). The format is documented in studies/scenes/README.md.
#pragma once

#include <toml++/toml.h>

#include <string>

#include "engine/scene/scene_config.hpp"
#include "engine/scene/table_reader.hpp"

namespace sandpile {

SceneConfig parse_scene(const toml::table& root, const std::string& source);
SceneConfig parse_scene_file(const std::string& path);
// Parses TOML text (for tests and for studies that build scenes in memory).
SceneConfig parse_scene_text(std::string_view text, const std::string& source);

// Effect E's own table of a scene file (top is its root), read and checked by E::read into
// c.effect_params; nothing for an effect without one. parse_scene does this for every effect of
// the list, on or off: a study may set the keys of an effect that only some of its runs have.
template <class E>
void read_effect_table(TableReader& top, const std::string& source, SceneConfig& c) {
  if constexpr (requires { E::table; }) {
    const std::string name(E::table);
    if (const auto* sub = top.subtable(name)) {
      TableReader t(*sub, name, source);
      E::read(t, params_of<E>(c));
      t.finish();
    }
  }
}

}  // namespace sandpile
