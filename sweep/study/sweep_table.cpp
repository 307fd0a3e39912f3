// The [sweep] table: axes (dotted scene keys, quoted or nested), grid / zip / list modes and the
// seeds, each value checked against the scene parser before any run is built.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "engine/scene/scene_file.hpp"
#include "engine/scene/table_reader.hpp"
#include "sweep/study/canonical_json.hpp"
#include "sweep/study/study_parts.hpp"

namespace sandpile::sweep {

namespace {

int line_of(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// TOML has nan and inf; no scene key takes them, and run ids (canonical JSON) cannot hold them.
bool has_non_finite(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return !std::isfinite(f->get());
  if (const auto* a = n.as_array())
    return std::any_of(a->begin(), a->end(), [](const toml::node& e) { return has_non_finite(e); });
  return false;
}

void require_finite(const toml::node& value, int line, const std::string& key,
                    const std::string& source) {
  if (!has_non_finite(value)) return;
  std::ostringstream text;
  value.visit([&](const auto& v) { text << v; });
  throw SceneError(source, line, key, fmt::format("finite numbers; got {}", text.str()));
}

// Flattens nested tables (`grain.L_over_r = ...` unquoted is a table in TOML) into dotted keys,
// so the quoted and the unquoted spelling mean the same axis; both at once is a duplicate.
void flatten(const toml::table& t, const std::string& prefix, const std::string& origin,
             const std::set<std::string>& reserved, const std::string& source,
             std::map<std::string, const toml::node*>& out) {
  for (const auto& [k, v] : t) {
    const std::string name =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (prefix.empty() && reserved.count(name)) continue;
    if (const auto* sub = v.as_table()) {
      flatten(*sub, name, origin, reserved, source, out);
      continue;
    }
    if (!out.emplace(name, &v).second)
      throw SceneError(source, line_of(v), origin + "." + name,
                       "each scene key once (duplicate axis: it is given both quoted and as a "
                       "dotted key)");
  }
}

Override make_override(const std::string& dotted, const toml::node& value,
                       const std::string& origin, const std::string& source) {
  const auto dot = dotted.find('.');
  const std::string section = dot == std::string::npos ? "" : dotted.substr(0, dot);
  const std::string key = dot == std::string::npos ? "" : dotted.substr(dot + 1);
  // Whether the section and key exist is the scene parser's call (check_against_scene).
  if (section.empty() || key.empty() || key.find('.') != std::string::npos)
    throw SceneError(source, line_of(value), origin,
                     "no such key (unknown key); a swept parameter is a scene key "
                     "\"section.key\", e.g. \"grain.L_over_r\"");
  if (section == "body")
    throw SceneError(source, line_of(value), origin,
                     "a key of a scene table; [[body]] is a list and cannot be swept");
  if (dotted == "scene.seed")
    throw SceneError(source, line_of(value), origin,
                     "seeds in sweep.seeds (a list, or { count, base }), not as an axis");
  return {section, key, &value, origin, line_of(value)};
}

// Applies the overrides to a copy of the base and parses it; the scene's complaint is quoted.
void check_against_scene(const ParameterSet& set, const toml::table& base,
                         const std::string& origin, int line, const std::string& what,
                         const std::string& source) {
  toml::table scene = base;
  for (const auto& o : set) set_scene_key(scene, o.section, o.key, *o.value);
  try {
    (void)parse_scene(scene, source);
  } catch (const SceneError& e) {
    throw SceneError(source, line, origin, fmt::format("{}: {}", what, complaint(e)));
  }
}

std::vector<std::uint64_t> read_seeds(const toml::node& n, const std::string& source,
                                      const InputLimits& limits) {
  constexpr auto max_seed = std::numeric_limits<std::int64_t>::max();
  std::vector<std::uint64_t> seeds;
  if (const auto* a = n.as_array()) {
    if (a->empty()) throw SceneError(source, line_of(n), "sweep.seeds", "at least one seed");
    for (const auto& e : *a) {
      const auto s = e.value_exact<std::int64_t>();
      if (!s || *s < 0)
        throw SceneError(source, line_of(n), "sweep.seeds", "integers ≥ 0, e.g. [1, 2, 3]");
      seeds.push_back(static_cast<std::uint64_t>(*s));
    }
  } else if (const auto* t = n.as_table()) {
    TableReader r(*t, "sweep.seeds", source);
    const auto count = r.integer("count", 1, 10'000'000);
    if (!count) r.fail("count", "the number of seeds, an integer ≥ 1");
    if (!limits.lifted && *count > limits.max_runs)
      r.fail("count", fmt::format("at most {} seeds, as a study has at most {} runs (--force "
                                  "lifts the limit); got {}",
                                  limits.max_runs, limits.max_runs, *count));
    const auto first = r.integer("base", 0, max_seed).value_or(1);
    r.finish();
    if (first > max_seed - (*count - 1)) r.fail("base", "base + count - 1 within a 64-bit seed");
    for (std::int64_t k = 0; k < *count; ++k)
      seeds.push_back(static_cast<std::uint64_t>(first + k));
  } else {
    throw SceneError(source, line_of(n), "sweep.seeds",
                     "a list of seeds [1, 2, 3] or a table { count = 5, base = 1 }");
  }
  std::set<std::uint64_t> seen;
  for (const auto s : seeds)
    if (!seen.insert(s).second)
      throw SceneError(source, line_of(n), "sweep.seeds",
                       fmt::format("each seed once; {} twice", s));
  return seeds;
}

std::vector<ParameterSet> read_axes(const std::map<std::string, const toml::node*>& axes,
                                    const std::string& mode, const toml::table& base,
                                    const std::string& source, const InputLimits& limits);

}  // namespace

SweepPlan read_sweep(const toml::table* sweep, const toml::table& base, const std::string& source,
                     const InputLimits& limits) {
  SweepPlan plan;
  if (!sweep) {
    plan.sets.emplace_back();  // the base scene alone
    return plan;
  }
  TableReader reader(*sweep, "sweep", source);
  const auto mode = reader.string("mode", {"grid", "zip", "list"}).value_or("grid");
  if (const auto* seeds = sweep->get("seeds")) plan.seeds = read_seeds(*seeds, source, limits);

  std::map<std::string, const toml::node*> axes;
  flatten(*sweep, "", "sweep", {"mode", "seeds", "set"}, source, axes);
  const auto* sets = sweep->get("set");
  if (mode != "list") {
    if (sets)
      throw SceneError(source, line_of(*sets), "sweep.set",
                       fmt::format("no [[sweep.set]] in mode \"{}\" (explicit sets need mode = "
                                   "\"list\")",
                                   mode));
    plan.sets = read_axes(axes, mode, base, source, limits);
    return plan;
  }
  if (!axes.empty())
    throw SceneError(source, line_of(*axes.begin()->second), "sweep." + axes.begin()->first,
                     "no axis in mode \"list\": every run's values go in a [[sweep.set]]");
  const auto* list = sets ? sets->as_array() : nullptr;
  if (!list || list->empty() || !list->is_array_of_tables())
    throw SceneError(source, sets ? line_of(*sets) : reader.line_of("mode"), "sweep.set",
                     "one or more [[sweep.set]] tables in mode \"list\"");
  if (!limits.lifted && list->size() > static_cast<std::size_t>(limits.max_runs))
    throw SceneError(source, line_of(*sets), "sweep.set",
                     fmt::format("at most {} sets (--force lifts the limit); got {}",
                                 limits.max_runs, list->size()));
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& table = *(*list)[i].as_table();
    const auto origin = fmt::format("sweep.set[{}]", i);
    std::map<std::string, const toml::node*> keys;
    flatten(table, "", origin, {}, source, keys);
    if (keys.empty())
      throw SceneError(source, line_of(table), origin, "at least one scene key in the set");
    ParameterSet set;
    for (const auto& [k, v] : keys) {
      require_finite(*v, line_of(*v), origin + "." + k, source);
      set.push_back(make_override(k, *v, origin + "." + k, source));
    }
    check_against_scene(set, base, origin, line_of(table), "this set is not a valid scene", source);
    plan.sets.push_back(std::move(set));
  }
  return plan;
}

namespace {

// Before any value is checked against the scene (the slow part, a scene parse per value): no
// axis above limits.max_axis_values, and no grid whose product exceeds limits.max_runs.
void check_axis_counts(const std::map<std::string, const toml::node*>& axes,
                       const std::string& mode, const std::string& source,
                       const InputLimits& limits) {
  if (limits.lifted) return;
  double product = 1;
  for (const auto& [name, node] : axes) {
    const auto* a = node->as_array();
    if (!a) continue;
    if (a->size() > limits.max_axis_values)
      throw SceneError(source, line_of(*node), "sweep." + name,
                       fmt::format("at most {} values on one axis (--force lifts the limit); got "
                                   "{}",
                                   limits.max_axis_values, a->size()));
    product = mode == "zip" ? std::max(product, static_cast<double>(a->size()))
                            : product * static_cast<double>(a->size());
  }
  if (product > static_cast<double>(limits.max_runs))
    throw SceneError(source, line_of(*axes.begin()->second), "sweep",
                     fmt::format("at most {} runs in a study (--force lifts the limit); these "
                                 "axes make {:.0f} parameter sets",
                                 limits.max_runs, product));
}

std::vector<ParameterSet> read_axes(const std::map<std::string, const toml::node*>& axes,
                                    const std::string& mode, const toml::table& base,
                                    const std::string& source, const InputLimits& limits) {
  check_axis_counts(axes, mode, source, limits);
  std::vector<std::vector<Override>> values;  // per axis, in key order
  for (const auto& [name, node] : axes) {
    const auto origin = "sweep." + name;
    (void)make_override(name, *node, origin, source);  // a misspelt key before a wrong type
    const auto* a = node->as_array();
    if (!a) throw SceneError(source, line_of(*node), origin, "an array of values, e.g. [2.5, 4]");
    if (a->empty())
      throw SceneError(source, line_of(*node), origin, "at least one value (empty axis)");
    std::vector<Override> axis;
    std::set<std::string> seen;
    for (const auto& v : *a) {
      if (v.is_table()) throw SceneError(source, line_of(*node), origin, "values, not tables");
      auto o = make_override(name, v, origin, source);
      o.line = line_of(*node);
      require_finite(v, o.line, origin, source);
      if (!seen.insert(canonical_json(v)).second)
        throw SceneError(source, o.line, origin,
                         fmt::format("each value once; {} twice", display_value(v)));
      check_against_scene({o}, base, origin, o.line,
                          fmt::format("value {} is not a valid scene value", display_value(v)),
                          source);
      axis.push_back(std::move(o));
    }
    values.push_back(std::move(axis));
  }
  std::vector<ParameterSet> sets;
  if (values.empty()) return {ParameterSet{}};
  if (mode == "zip") {
    const auto n = values.front().size();
    auto it = axes.begin();
    for (std::size_t k = 0; k < values.size(); ++k, ++it)
      if (values[k].size() != n)
        throw SceneError(source, values[k].front().line, "sweep." + it->first,
                         fmt::format("{} values, as many as sweep.{} has (zip axes run in "
                                     "parallel); got {}",
                                     n, axes.begin()->first, values[k].size()));
    for (std::size_t i = 0; i < n; ++i) {
      ParameterSet set;
      for (const auto& axis : values) set.push_back(axis[i]);
      sets.push_back(std::move(set));
    }
    return sets;
  }
  // Grid: the cartesian product, the first axis (in key order) outermost.
  std::vector<std::size_t> index(values.size(), 0);
  while (true) {
    ParameterSet set;
    for (std::size_t k = 0; k < values.size(); ++k) set.push_back(values[k][index[k]]);
    sets.push_back(std::move(set));
    std::size_t k = values.size();
    while (k > 0 && ++index[k - 1] == values[k - 1].size()) index[--k] = 0;
    if (k == 0) return sets;
  }
}

}  // namespace

}  // namespace sandpile::sweep
