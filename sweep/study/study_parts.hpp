// The pieces of a study file between parsing and the finished runs: the parameter sets the
// [sweep] table asks for, the seeds, and the [derived] rules. Internal to sandpile_study.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/scene_config.hpp"
#include "engine/scene/scene_error.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::sweep {

// One scene key set by the sweep, e.g. grain.L_over_r = 4.
struct Override {
  std::string section;        // "grain"
  std::string key;            // "L_over_r"
  const toml::node* value{};  // owned by the study file's parsed table
  std::string origin;         // where the study file says it, for messages: "sweep.grain.L_over_r"
  int line = 0;               // of the study file
  std::string dotted() const { return section + "." + key; }
};
using ParameterSet = std::vector<Override>;

struct SweepPlan {
  std::vector<ParameterSet> sets;                   // in run order
  std::optional<std::vector<std::uint64_t>> seeds;  // none: the base scene's own seed
};

struct DerivedRules {
  bool constant_grain_mass = false;  // density = "constant-grain-mass" (SPEC 6, 8.4)
  double reference_ratio = 4;        // L/r at which a grain has the base scene's density
  int line = 0;
};

// `base` is the base scene table; every axis value and every set is applied to a copy of it
// and parsed, so that a key or value the scene does not take is reported at the sweep.
// The counts of `limits` are checked before the values are: an axis, or a grid's product,
// beyond them is refused without building it.
SweepPlan read_sweep(const toml::table* sweep, const toml::table& base, const std::string& source,
                     const InputLimits& limits);
DerivedRules read_derived(const toml::table* derived, const std::string& source);

// Sets key section.key of a scene table to a copy of value, creating the section if needed.
void set_scene_key(toml::table& scene, const std::string& section, const std::string& key,
                   const toml::node& value);

// The message of a SceneError without its "file:line: " prefix, to quote it inside another.
std::string complaint(const SceneError& e);

// Every parameter set with every seed, resolved, derived, parsed and named (study.runs).
std::vector<RunPlan> expand_runs(const SweepPlan& plan, const DerivedRules& derived,
                                 const toml::table& base, const SceneConfig& base_config,
                                 const std::string& source);

}  // namespace sandpile::sweep
