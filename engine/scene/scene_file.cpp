#include "engine/scene/scene_file.hpp"

#include <fmt/format.h>

#include <limits>

#include "engine/scene/effect_rules.hpp"
#include "engine/scene/table_reader.hpp"

namespace sandpile {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

template <class T>
void set_if(std::optional<T> v, T& out) {
  if (v) out = *v;
}

void read_scene_section(TableReader& t, SceneConfig& c, std::string& integrator,
                        std::string& rotation) {
  const auto model = t.string("model", {"disk", "composite"});
  if (model) c.model = *model == "disk" ? GrainModel::disk : GrainModel::composite;
  if (const auto effects = t.strings("effects")) {
    bool contact = false;
    for (const auto& e : *effects) {
      const auto it = std::find_if(effect_names.begin(), effect_names.end(),
                                   [&](const auto& n) { return n.name == e; });
      if (it == effect_names.end()) {
        std::string known;
        for (const auto& n : effect_names)
          known += fmt::format("{}{}", known.empty() ? "" : ", ", n.name);
        t.fail("effects", fmt::format("effects among {}; got \"{}\"", known, e));
      }
      if (it->bit == 0) contact = true;
      c.effects |= it->bit;
    }
    if (!contact) t.fail("effects", "a list that includes \"contact\"");
  } else {
    t.fail("effects",
           "a list of effects, e.g. [\"gravity\", \"contact\", \"springs\", \"platform\"]");
  }
  set_if(t.string("integrator", {"gear3", "gear4", "gear5", "gear6", "verlet"}), integrator);
  set_if(t.string("rotation_integrator", {"gear3", "gear4", "gear5", "gear6"}), rotation);
  if (auto dt = t.number("dt", 0, inf, true)) c.dt_s = *dt;
  set_if(t.number("steps_per_contact", 1, 1e6), c.steps_per_contact);
  set_if(t.number("skin", 0, 10, true), c.skin_fraction);
  if (auto s = t.integer("seed", 0, std::numeric_limits<std::int64_t>::max()))
    c.seed = static_cast<std::uint64_t>(*s);
}

void read_material(TableReader& t, Material& m) {
  set_if(t.number("Y", 0, inf, true), m.normal_stiffness);
  set_if(t.number("gamma", 0, inf), m.normal_damping);
  set_if(t.number("alpha", 0, inf, true), m.spring_stiffness);
  set_if(t.number("gamma_sp", 0, inf), m.spring_damping);
  set_if(t.number("gamma_s", 0, inf), m.tangential_damping);
  set_if(t.number("mu", 0, inf), m.friction_coefficient);
  set_if(t.number("density", 0, inf, true), m.density);
  set_if(t.number("g", 0, inf), m.gravity);
}

void read_grain(TableReader& t, SceneConfig& c) {
  // Defaults of SPEC 2.4: L = 3 mm for composite grains, r̄ = 3 mm for round ones.
  if (c.model == GrainModel::composite) {
    set_if(t.number("L", 0, inf, true), c.grain.size_m);
    set_if(t.number("L_over_r", 2, inf), c.grain.l_over_r);
    if (t.has("radius")) t.fail("radius", "no radius for composite grains (use L and L_over_r)");
  } else {
    set_if(t.number("radius", 0, inf, true), c.grain.size_m);
    if (t.has("L")) t.fail("L", "no L for round disks (use radius)");
    if (t.has("L_over_r")) t.fail("L_over_r", "no L_over_r for round disks (use radius)");
  }
  set_if(t.number("spread", 0, 1, false, true), c.grain.relative_spread);
  set_if(t.number("clip_sigmas", 0, 10, true), c.grain.clip_sigmas);
}

void read_drop(TableReader& t, DropParams& d) {
  set_if(t.integer("grains", 0, 100'000'000), d.grains);
  set_if(t.number("height", 0, inf), d.height_m);
  set_if(t.number("offset", 0, inf), d.offset_m);
  set_if(t.number("v_rest", 0, inf, true), d.v_rest_m_s);
  set_if(t.number("settle_window", 0, inf), d.settle_window_s);
  set_if(t.number("max_time", 0, inf, true), d.max_time_s);
  set_if(t.number("check_interval", 0, inf, true), d.check_interval_s);
}

void read_guard(TableReader& t, GuardParams& g) {
  set_if(t.number("max_overlap", 0, 2, true), g.max_overlap_fraction);
  set_if(t.number("energy_factor", 1, inf), g.energy_growth_factor);
}

void read_measure(TableReader& t, MeasureParams& m) {
  set_if(t.number("bin_width", 0, inf, true), m.bin_width_m);
  set_if(t.number("flank_top", 0, 1, false, true), m.flank_top_fraction);
  set_if(t.number("flank_toe", 0, 1, false, true), m.flank_toe_fraction);
  set_if(t.number("avalanche_threshold", 0, inf, true), m.avalanche_threshold_m);
  if (m.flank_top_fraction + m.flank_toe_fraction >= 1)
    t.fail("flank_toe", "flank_top + flank_toe < 1, so that some flank is left to fit");
}

BodySpec read_body(TableReader& t) {
  BodySpec b;
  const auto kind = t.string("kind", {"disk", "grain"});
  if (!kind) t.fail("kind", "\"disk\" or \"grain\"");
  b.kind = *kind == "disk" ? BodySpec::Kind::disk : BodySpec::Kind::grain;
  const auto x = t.pair("x");
  if (!x) t.fail("x", "a position [x, y] in m");
  b.position = {(*x)[0], (*x)[1]};
  if (auto v = t.pair("v")) b.velocity = {(*v)[0], (*v)[1]};
  if (b.kind == BodySpec::Kind::disk) {
    const auto r = t.number("r", 0, inf, true);
    if (!r) t.fail("r", "a radius in m, > 0");
    b.radius_m = *r;
  } else {
    const auto L = t.number("L", 0, inf, true);
    if (!L) t.fail("L", "a grain size L in m, > 0");
    b.side_m = *L;
    set_if(t.number("L_over_r", 2, inf), b.l_over_r);
  }
  set_if(t.number("angle", -inf, inf), b.angle_rad);
  set_if(t.number("omega", -inf, inf), b.omega_rad_s);
  return b;
}

template <class F>
void section(TableReader& root, const std::string& name, const std::string& source, F&& f) {
  if (const auto* sub = root.subtable(name)) {
    TableReader t(*sub, name, source);
    f(t);
    t.finish();
  }
}

}  // namespace

SceneConfig parse_scene(const toml::table& root, const std::string& source) {
  SceneConfig c;
  c.source = source;
  TableReader top(root, "", source);
  std::string integrator = "gear6", rotation = "gear4";
  const auto* scene = top.subtable("scene");
  if (!scene) throw SceneError(source, 1, "scene", "a [scene] table with model and effects");
  {
    TableReader t(*scene, "scene", source);
    read_scene_section(t, c, integrator, rotation);
    t.finish();
    try {
      c.integrator = IntegratorChoice::parse(integrator, rotation[4] - '0');
    } catch (const std::invalid_argument& e) {
      t.fail("integrator", e.what());
    }
  }
  section(top, "material", source, [&](TableReader& t) { read_material(t, c.material); });
  section(top, "grain", source, [&](TableReader& t) { read_grain(t, c); });
  AllEffects::for_each([&]<class E>() { read_effect_table<E>(top, source, c); });
  section(top, "drop", source, [&](TableReader& t) { read_drop(t, c.drop); });
  section(top, "guard", source, [&](TableReader& t) { read_guard(t, c.guard); });
  section(top, "measure", source, [&](TableReader& t) { read_measure(t, c.measure); });
  section(top, "run", source, [&](TableReader& t) {
    if (auto u = t.number("until", 0, inf, true)) c.run_until_s = *u;
  });
  if (const auto* bodies = top.array_of_tables("body")) {
    std::size_t k = 0;
    for (const auto& node : *bodies) {
      TableReader t(*node.as_table(), fmt::format("body[{}]", k++), source);
      c.bodies.push_back(read_body(t));
      t.finish();
    }
  }
  top.finish();

  if (auto why = invalid_effect_reason(c.effects, c.model); !why.empty())
    throw SceneError(source, static_cast<int>(scene->source().begin.line), "scene.effects", why);
  check_effect_params(c);
  if (c.drops() && !c.has(effect_platform))
    throw SceneError(source, 0, "scene.effects",
                     "\"platform\" for drop-and-relax ([drop] grains > 0)");
  if (c.drops() && !c.has(effect_gravity))
    throw SceneError(source, 0, "scene.effects",
                     "\"gravity\" for drop-and-relax ([drop] grains > 0)");
  // grains = 0 written out is the mistake, not a missing [run] section.
  const auto* drop = root.get("drop");
  const auto* grains = drop && drop->is_table() ? drop->as_table()->get("grains") : nullptr;
  if (!c.drops() && c.bodies.empty() && grains)
    throw SceneError(source, static_cast<int>(grains->source().begin.line), "drop.grains",
                     "an integer ≥ 1, the grains to drop; got 0, and the scene has no [[body]] "
                     "to integrate instead");
  if (!c.drops() && !c.run_until_s)
    throw SceneError(source, 0, "run.until",
                     "a duration in s for explicit bodies, or [drop] grains > 0");
  if (!c.drops() && c.bodies.empty())
    throw SceneError(source, 0, "body", "at least one [[body]] or [drop] grains > 0");
  for (std::size_t k = 0; k < c.bodies.size(); ++k) {
    const bool grain = c.bodies[k].kind == BodySpec::Kind::grain;
    if (grain != (c.model == GrainModel::composite))
      throw SceneError(source, 0, fmt::format("body[{}].kind", k),
                       grain ? "\"disk\" in a scene of model \"disk\""
                             : "\"grain\" in a scene of model \"composite\"");
  }
  return c;
}

SceneConfig parse_scene_text(std::string_view text, const std::string& source) {
  try {
    return parse_scene(toml::parse(text, source), source);
  } catch (const toml::parse_error& e) {
    throw SceneError(source, static_cast<int>(e.source().begin.line), "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

SceneConfig parse_scene_file(const std::string& path) {
  try {
    return parse_scene(toml::parse_file(path), path);
  } catch (const toml::parse_error& e) {
    const std::string what(e.description());
    throw SceneError(path, static_cast<int>(e.source().begin.line), "",
                     what.find("File could not be opened") != std::string::npos
                         ? "cannot open the file"
                         : fmt::format("TOML syntax error: {}", what));
  }
}

}  // namespace sandpile
