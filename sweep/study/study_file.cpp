// Study files: the [study] header, the base scene (a file, inline sections, or a file with inline
// sections over it), then [derived] and [sweep] expanded into runs (study_parts.hpp).
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/scene/scene_file.hpp"
#include "engine/scene/table_reader.hpp"
#include "sweep/study/study.hpp"
#include "sweep/study/study_parts.hpp"

namespace sandpile::sweep {

namespace {

constexpr std::array<std::string_view, 3> study_keys{"study", "sweep", "derived"};
bool among(const auto& list, std::string_view key) {
  return std::find(list.begin(), list.end(), key) != list.end();
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw SceneError(source, static_cast<int>(e.source().begin.line), "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

// Why a file cannot be read as a study or scene, or nullopt when it can: checked on the file's
// kind and size before a byte is read (/dev/zero once took 2 GB in 4 s).
std::optional<std::string> unreadable_because(const std::string& path, const InputLimits& limits) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    return fmt::format("cannot open it: {}", std::strerror(errno));
  if (S_ISDIR(info.st_mode)) return std::string("it is a folder, not a file");
  if (!S_ISREG(info.st_mode))
    return std::string("it is not a regular file (a device, pipe or socket)");
  if (static_cast<std::uintmax_t>(info.st_size) > limits.max_file_bytes)
    return fmt::format("it is {} bytes, more than the {} a study or scene file may have",
                       info.st_size, limits.max_file_bytes);
  if (::access(path.c_str(), R_OK) != 0)
    return fmt::format("cannot read it: {}", std::strerror(errno));
  return std::nullopt;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Header {
  std::string name;
  std::optional<std::string> base;
  int base_line = 0;
  std::int64_t checkpoint_every = 50;
  std::vector<std::int64_t> snapshots;
  int snapshots_line = 0;
};

Header read_header(const toml::table& root, const std::string& source) {
  TableReader top(root, "", source);
  const auto* study = top.subtable("study");
  if (!study) throw SceneError(source, 1, "study", "a [study] table with at least name = \"...\"");
  TableReader t(*study, "study", source);
  Header h;
  const auto name = t.string("name");
  if (!name || name->empty()) t.fail("name", "a non-empty study name, e.g. name = \"shape\"");
  // The name is printed in tables, logs and file names: not blank, and nothing a terminal would
  // act on (a newline, an escape sequence).
  if (name->find_first_not_of(" \t") == std::string::npos)
    t.fail("name", "a study name with more than blanks, e.g. name = \"shape\"");
  if (std::any_of(name->begin(), name->end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; }))
    t.fail("name", "a study name without control characters (newlines, tabs, escapes)");
  h.name = *name;
  h.base = t.string("base");
  h.base_line = t.line_of("base");
  h.checkpoint_every = t.integer("checkpoint_every", 1, 1'000'000'000).value_or(50);
  if (const auto* node = study->get("snapshots")) {
    h.snapshots_line = t.line_of("snapshots");
    const auto* a = node->as_array();
    if (!a) t.fail("snapshots", "an array of drop counts, e.g. [100, 300]");
    for (const auto& e : *a) {
      const auto k = e.value_exact<std::int64_t>();
      if (!k || *k < 1) t.fail("snapshots", "drop counts, integers ≥ 1");
      if (std::find(h.snapshots.begin(), h.snapshots.end(), *k) != h.snapshots.end())
        t.fail("snapshots", fmt::format("each drop count once; {} twice", *k));
      h.snapshots.push_back(*k);
    }
    std::sort(h.snapshots.begin(), h.snapshots.end());
  }
  // TableReader has no integer arrays, so the keys are checked here instead of t.finish().
  for (const auto& [k, v] : *study)
    if (!among(std::array<std::string_view, 4>{"name", "base", "checkpoint_every", "snapshots"},
               k.str()))
      throw SceneError(source, static_cast<int>(k.source().begin.line),
                       "study." + std::string(k.str()), "no such key (unknown key)");
  return h;
}

// Inline sections override the base file key by key; a [[body]] list replaces the base's.
void merge_into(toml::table& base, toml::table& inline_part) {
  for (auto&& [k, v] : inline_part) {
    auto* into = base.get(k.str());
    if (v.is_table() && into && into->is_table()) {
      for (auto&& [k2, v2] : *v.as_table())
        v2.visit([&, &key = k2](auto& n) {
          into->as_table()->insert_or_assign(key.str(), std::move(n));
        });
    } else {
      v.visit([&, &key = k](auto& n) { base.insert_or_assign(key.str(), std::move(n)); });
    }
  }
}

toml::table base_scene(const std::string& text, const Header& h, const std::string& source,
                       const InputLimits& limits) {
  // Parsed a second time rather than copied: copies of TOML nodes lose their line numbers.
  toml::table inline_part = parse_toml(text, source);
  for (const auto key : study_keys) inline_part.erase(key);
  if (!h.base) {
    if (!inline_part.contains("scene"))
      throw SceneError(source, 1, "study.base",
                       "a base scene: base = \"scene.toml\" in [study], or inline [scene], "
                       "[grain], [drop], ... sections");
    return inline_part;
  }
  namespace fs = std::filesystem;
  const auto path = (fs::path(source).parent_path() / *h.base).lexically_normal().string();
  if (const auto why = unreadable_because(path, limits))
    throw SceneError(source, h.base_line, "study.base",
                     fmt::format("a readable scene file; '{}': {}", path, *why));
  toml::table base = parse_toml(read_text(path), path);
  (void)parse_scene(base, path);  // the base file's own mistakes are reported against it
  if (base.contains("study") || base.contains("sweep"))
    throw SceneError(source, h.base_line, "study.base", "a scene file, not a study file");
  merge_into(base, inline_part);
  return base;
}

// The engine reads effects as a set, but the study's run ids hash the list as written: a
// repeated name would give new run ids for the same physics. Refused; reordering the list still
// gives new ids, since canonicalising it would change the ids of studies already stored.
void refuse_repeated_effects(const toml::table& base, const std::string& source) {
  const auto* effects = base.at_path("scene.effects").as_array();
  if (!effects) return;
  std::set<std::string> seen;
  for (const auto& e : *effects) {
    const auto name = e.value<std::string>();
    if (name && !seen.insert(*name).second)
      throw SceneError(source, static_cast<int>(e.source().begin.line), "scene.effects",
                       fmt::format("each effect once; \"{}\" twice", *name));
  }
}

}  // namespace

Study load_study_text(std::string_view text_view, const std::string& source,
                      const InputLimits& limits) {
  const std::string text(text_view);
  const toml::table root = parse_toml(text, source);
  // Other top-level keys are the base scene's: parse_scene names any it does not know.
  const Header header = read_header(root, source);
  const toml::table base = base_scene(text, header, source, limits);
  refuse_repeated_effects(base, source);
  const SceneConfig base_config = parse_scene(base, source);
  TableReader top(root, "", source);
  const auto derived = read_derived(top.subtable("derived"), source);
  const auto plan = read_sweep(top.subtable("sweep"), base, source, limits);
  const double runs = static_cast<double>(plan.sets.size()) *
                      static_cast<double>(plan.seeds ? plan.seeds->size() : 1);
  if (!limits.lifted && runs > static_cast<double>(limits.max_runs))
    throw SceneError(source, 0, "sweep",
                     fmt::format("at most {} runs in a study (--force lifts the limit); its "
                                 "parameter sets and seeds make {:.0f}",
                                 limits.max_runs, runs));

  Study study;
  study.name = header.name;
  study.path = source;
  study.text = text;
  study.checkpoint_every = header.checkpoint_every;
  study.snapshot_drops = header.snapshots;
  study.runs = expand_runs(plan, derived, base, base_config, source);
  std::int64_t most_drops = 0;
  for (const auto& r : study.runs) most_drops = std::max(most_drops, r.scene.drop.grains);
  if (!study.snapshot_drops.empty() && study.snapshot_drops.back() > most_drops)
    throw SceneError(source, header.snapshots_line, "study.snapshots",
                     fmt::format("drop counts a run reaches (at most {} drops here); got {}",
                                 most_drops, study.snapshot_drops.back()));
  return study;
}

std::string read_input_file(const std::string& path, const InputLimits& limits) {
  if (const auto why = unreadable_because(path, limits)) throw SceneError(path, 0, "", *why);
  return read_text(path);
}

Study load_study(const std::string& path, const InputLimits& limits) {
  return load_study_text(read_input_file(path, limits), path, limits);
}

}  // namespace sandpile::sweep
