// From parameter sets and seeds to runs: each run's scene table is the base with the set's
// overrides, its seed and the derived values; its canonical JSON names it (run_identity.hpp).
#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "engine/effects/contact_params.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/state/grain_geometry.hpp"
#include "sweep/study/canonical_json.hpp"
#include "sweep/study/run_identity.hpp"
#include "sweep/study/study_parts.hpp"

namespace sandpile::sweep {

void set_scene_key(toml::table& scene, const std::string& section, const std::string& key,
                   const toml::node& value) {
  if (!scene.contains(section)) scene.insert(section, toml::table{});
  auto* t = scene.get(section)->as_table();
  // The base scene was parsed before any override, so its sections are tables.
  if (!t) throw std::logic_error(fmt::format("scene section '{}' is not a table", section));
  value.visit([&](const auto& v) { t->insert_or_assign(key, v); });
}

std::string complaint(const SceneError& e) {
  const std::string what = e.what();
  const auto prefix =
      e.line() > 0 ? fmt::format("{}:{}: ", e.source(), e.line()) : fmt::format("{}: ", e.source());
  return what.starts_with(prefix) ? what.substr(prefix.size()) : what;
}

namespace {

std::string make_label(const ParameterSet& set, std::uint64_t seed) {
  std::string label;
  for (const auto& o : set) label += fmt::format("{}={} ", o.dotted(), display_value(*o.value));
  return label + fmt::format("seed={}", seed);
}

SceneConfig parse_run(const toml::table& table, const std::string& label, int line,
                      const std::string& source) {
  try {
    return parse_scene(table, source);
  } catch (const SceneError& e) {
    throw SceneError(source, line, e.key(), fmt::format("run {}: {}", label, complaint(e)));
  }
}

void check_derived_inputs(const SweepPlan& plan, const DerivedRules& derived,
                          const std::string& source) {
  if (!derived.constant_grain_mass) return;
  for (const auto& set : plan.sets)
    for (const auto& o : set)
      if (o.dotted() == "material.density")
        throw SceneError(source, o.line, o.origin,
                         "no material.density in the sweep: [derived] density sets it (the base "
                         "scene's material.density is the reference density)");
}

// The table a run is named by: the scene's, without the [contact] options set to their
// defaults (and without [contact] if nothing is left in it), so that a study that names the
// default treatment runs the same runs, with the same ids, as one from before the options.
toml::table identity_table(const toml::table& table) {
  const auto* contact = table.get_as<toml::table>(contact_table);
  if (!contact) return table;
  toml::table out = table;
  auto& c = *out.get_as<toml::table>(contact_table);
  for (const auto& [key, value] : contact_option_defaults)
    if (const auto* s = c.get_as<std::string>(key); s && s->get() == value) c.erase(key);
  if (c.empty()) out.erase(contact_table);
  return out;
}

}  // namespace

std::vector<RunPlan> expand_runs(const SweepPlan& plan, const DerivedRules& derived,
                                 const toml::table& base, const SceneConfig& base_config,
                                 const std::string& source) {
  check_derived_inputs(plan, derived, source);
  const auto seeds = plan.seeds.value_or(std::vector<std::uint64_t>{base_config.seed});
  std::vector<RunPlan> runs;
  std::map<std::string, std::string> labels_by_id;
  for (const auto& set : plan.sets) {
    const int line = set.empty() ? 0 : set.front().line;
    for (const auto seed : seeds) {
      RunPlan run;
      run.seed = seed;
      run.label = make_label(set, seed);
      toml::table table = base;
      for (const auto& o : set) set_scene_key(table, o.section, o.key, *o.value);
      set_scene_key(table, "scene", "seed",
                    toml::value<std::int64_t>(static_cast<std::int64_t>(seed)));
      run.scene = parse_run(table, run.label, line, source);
      if (derived.constant_grain_mass) {
        if (run.scene.model != GrainModel::composite)
          throw SceneError(source, derived.line, "derived.density",
                           fmt::format("run {}: composite grains (scene.model = \"composite\"); "
                                       "constant-grain-mass keeps the mass of the five-disk grain",
                                       run.label));
        // Eq. 17 as corrected in SPEC 8.4: ρ(a)·A(a) = ρ0·A(a0) at fixed L.
        const double density = density_for_constant_mass(
            base_config.material.density, derived.reference_ratio, run.scene.grain.l_over_r);
        set_scene_key(table, "material", "density", toml::value<double>(density));
        run.scene = parse_run(table, run.label, line, source);
      }
      run.params_json = canonical_json(identity_table(table));
      run.id = run_id(run.params_json, model_version_of(run.scene.effects));
      const auto [it, fresh] = labels_by_id.emplace(run.id, run.label);
      if (!fresh)
        throw SceneError(source, line, "sweep",
                         fmt::format("each run once; runs '{}' and '{}' have the same parameters "
                                     "and seed",
                                     it->second, run.label));
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

}  // namespace sandpile::sweep
