// The change is described as the parameters that differ at the first run that differs, read
// from the canonical params_json of both sides (nlohmann-json parses them).
#include "sweep/study/study_identity.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "sweep/study/run_identity.hpp"

namespace sandpile::sweep {

namespace {

using Flat = std::map<std::string, std::string>;

void flatten(const nlohmann::json& value, const std::string& prefix, Flat& out) {
  if (value.is_object()) {
    for (const auto& [key, inner] : value.items()) {
      flatten(inner, prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  out[prefix] = value.dump();
}

Flat flat_params(const std::string& params_json) {
  Flat out;
  flatten(nlohmann::json::parse(params_json, nullptr, false), "", out);
  return out;
}

// "drop.grains 20 → 30, material.mu 0.5 → (none)", at most four keys.
std::string parameter_difference(const std::string& stored, const std::string& current) {
  const Flat a = flat_params(stored), b = flat_params(current);
  std::vector<std::string> changes;
  std::map<std::string, std::pair<std::string, std::string>> keys;
  for (const auto& [k, v] : a) keys[k].first = v;
  for (const auto& [k, v] : b) keys[k].second = v;
  for (const auto& [k, v] : keys) {
    if (v.first == v.second) continue;
    changes.push_back(fmt::format("{} {} → {}", k, v.first.empty() ? "(none)" : v.first,
                                  v.second.empty() ? "(none)" : v.second));
  }
  if (changes.empty()) return {};
  std::string text;
  for (std::size_t k = 0; k < changes.size() && k < 4; ++k) text += (k ? ", " : "") + changes[k];
  if (changes.size() > 4) text += fmt::format(" and {} more", changes.size() - 4);
  return text;
}

std::string first_run_change(const Study& current, const store::StoredStudy& stored) {
  for (const auto& member : stored.members) {
    const auto position = static_cast<std::size_t>(member.position);
    if (position >= current.runs.size()) {
      return fmt::format("the stored run {} at position {} is not in the file", member.run_id,
                         member.position);
    }
    const RunPlan& plan = current.runs[position];
    if (plan.id == member.run_id) continue;
    const std::string params = parameter_difference(member.params_json, plan.params_json);
    if (!params.empty()) return fmt::format("run {}: {}", member.position, params);
    // The same parameters under another id: a renamed run (renamed_runs), not a change.
  }
  return {};
}

}  // namespace

std::vector<RenamedRun> renamed_runs(const Study& current, const store::StoredStudy& stored) {
  std::vector<RenamedRun> out;
  for (const auto& member : stored.members) {
    const auto position = static_cast<std::size_t>(member.position);
    if (position >= current.runs.size()) continue;
    const RunPlan& plan = current.runs[position];
    if (plan.id != member.run_id && plan.params_json == member.params_json)
      out.push_back({member.position, member.run_id, plan.id});
  }
  return out;
}

std::optional<std::string> study_change(const Study& current, const store::StoredStudy& stored,
                                        std::string_view database) {
  std::string what = first_run_change(current, stored);
  if (what.empty()) {
    try {
      const Study before =
          load_study_text(stored.text, fmt::format("{} (study '{}')", database, stored.name));
      if (before.runs.size() != current.runs.size()) {
        what = fmt::format("the stored study has {} runs, the file {}", before.runs.size(),
                           current.runs.size());
      } else {
        for (std::size_t k = 0; k < before.runs.size() && what.empty(); ++k) {
          if (before.runs[k].id == current.runs[k].id) continue;
          what = fmt::format(
              "run {}: {}", k,
              parameter_difference(before.runs[k].params_json, current.runs[k].params_json));
        }
      }
    } catch (const SceneError&) {
      // A stored text this build no longer reads: its runs, compared above, are what counts.
    }
  }
  if (what.empty()) return std::nullopt;
  return fmt::format(
      "{}: study '{}' is stored in {} with other content: {}. Nothing was run or written. Give "
      "the file a new [study] name to keep both, or remove the stored one first: sandpile "
      "forget {} --study {}",
      current.path, current.name, database, what, database, current.name);
}

}  // namespace sandpile::sweep
