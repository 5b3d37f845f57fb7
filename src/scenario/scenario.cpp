#include "scenario/scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rigid/ramp_geometry.hpp"
#include "scenario/accuracy.hpp"
#include "scenario/fidelity.hpp"
#include "scenario/input_error.hpp"
#include "scenario/table_reader.hpp"

namespace drumroll {

namespace fs = std::filesystem;

namespace {

// Paths in a scenario are relative to the scenario file.
std::string resolve(const std::string& scenario_file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

void apply_override(toml::table& root, const Override& o, const std::string& file) {
  toml::table* t = &root;
  std::string key = o.key;
  std::size_t dot;
  while ((dot = key.find('.')) != std::string::npos) {
    const std::string head = key.substr(0, dot);
    key = key.substr(dot + 1);
    toml::node* n = t->get(head);
    if (!n) {
      t->insert(head, toml::table{});
      n = t->get(head);
    }
    // An array of tables is entered by index: wall.0.radius.
    if (n->is_array()) {
      const std::size_t next = key.find('.');
      const std::string index = key.substr(0, next);
      char* end = nullptr;
      const unsigned long i = std::strtoul(index.c_str(), &end, 10);
      toml::array& arr = *n->as_array();
      if (index.empty() || *end != '\0' || next == std::string::npos || i >= arr.size() || !arr[i].is_table())
        throw_key_error("--set", o.key, o.value,
                        "'" + head + "' is an array of " + std::to_string(arr.size()) + " tables in " + file +
                            "; address an element as " + head + ".<index>.<key>");
      key = key.substr(next + 1);
      n = &arr[i];
    }
    if (!n->is_table()) throw_key_error("--set", o.key, o.value, "'" + head + "' is not a table in " + file);
    t = n->as_table();
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    parsed.insert("v", o.value);  // a bare word is a string
  }
  t->insert_or_assign(key, *parsed.get("v"));
}

dem::ContactLaw read_law(TableReader& t, const dem::ContactLaw& base) {
  dem::ContactLaw law = base;
  law.k_n = t.number("k_n", dim::kStiffness, base.k_n, Bounds::positive());
  // k_t follows k_n (2/7) unless it is given, also when only the wall's k_n is overridden.
  const double kt_default = t.has("k_n") ? law.k_n * 2.0 / 7.0 : base.k_t;
  law.k_t = t.number("k_t", dim::kStiffness, kt_default, Bounds::positive());
  law.restitution = t.number("restitution", dim::kNone, base.restitution, Bounds::open_closed(0, 1));
  law.friction = t.number("friction", dim::kNone, base.friction, Bounds::non_negative());
  law.tangential_damping_ratio =
      t.number("tangential_damping_ratio", dim::kNone, base.tangential_damping_ratio, Bounds::non_negative());
  law.clip_attractive = t.boolean("clip_attractive", base.clip_attractive);
  return law;
}

dem::ShapeKind read_shape(TableReader& t, const std::string& fallback) {
  return t.string("shape", fallback, {"sphere", "superquadric"}) == "sphere" ? dem::ShapeKind::Sphere
                                                                            : dem::ShapeKind::Superquadric;
}

ParticleDef read_particle(TableReader& t) {
  ParticleDef p;
  p.shape = read_shape(t, "sphere");
  if (p.shape == dem::ShapeKind::Sphere) {
    p.radius = t.number("radius", dim::kLength, std::nullopt, Bounds::positive());
  } else {
    const auto h = t.numbers("half_axes", dim::kLength, 3, std::nullopt, Bounds::positive());
    p.half_axes = Vec3(h[0], h[1], h[2]);
    p.blockiness = t.number("blockiness", dim::kNone, std::nullopt, Bounds::closed(2, 50));
  }
  p.density = t.number("density", dim::kDensity, std::nullopt, Bounds::positive());
  p.position = t.vec3("position", dim::kLength, std::nullopt);
  p.velocity = t.vec3("velocity", dim::kVelocity, Vec3::Zero());
  p.angular_velocity = t.vec3("angular_velocity", dim::kAngularVelocity, Vec3::Zero());
  const auto q = t.numbers("orientation", dim::kNone, 4, std::vector<double>{1, 0, 0, 0});
  p.orientation = Quat(q[0], q[1], q[2], q[3]);
  if (p.orientation.norm() < 1e-12) t.fail("orientation", "must be a non-zero quaternion [w, x, y, z]");
  p.orientation.normalize();
  t.finish();
  return p;
}

PopulationDef read_population(TableReader& t, const std::string& file) {
  PopulationDef p;
  p.present = true;
  p.from = resolve(file, t.string("from", ""));
  p.save_settled = resolve(file, t.string("save_settled", ""));
  p.shape = read_shape(t, "sphere");
  p.count = t.optional_integer("count", 0, 50'000'000);
  p.fill = t.optional_number("fill", dim::kNone, Bounds::open_closed(0, 1));
  if (p.count && p.fill) t.fail("fill", "give either 'count' or 'fill', not both");
  if (!p.count && !p.fill && p.from.empty()) t.fail("count", "a population needs 'count', 'fill' or 'from'");
  p.packing_fraction = t.number("packing_fraction", dim::kNone, 0.6, Bounds::open_closed(0, 0.75));
  p.density = t.number("density", dim::kDensity, 1600.0, Bounds::positive());
  p.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0));
  if (p.shape == dem::ShapeKind::Sphere) {
    if (t.has("radius")) {
      p.radius_min = p.radius_max = t.number("radius", dim::kLength, std::nullopt, Bounds::positive());
    } else if (p.from.empty() || t.has("radius_min")) {
      p.radius_min = t.number("radius_min", dim::kLength, std::nullopt, Bounds::positive());
      p.radius_max = t.number("radius_max", dim::kLength, std::nullopt, Bounds::positive());
      if (p.radius_max < p.radius_min) t.fail("radius_max", "must be >= radius_min");
    }
  } else {
    p.major_axis_min = t.number("major_axis_min", dim::kLength, p.major_axis_min, Bounds::positive());
    p.major_axis_max = t.number("major_axis_max", dim::kLength, p.major_axis_max, Bounds::positive());
    if (p.major_axis_max < p.major_axis_min) t.fail("major_axis_max", "must be >= major_axis_min");
    p.major_axis_is_full_length = t.string("major_axis_is", "full_length", {"full_length", "half_length"}) == "full_length";
    p.aspect_min = t.number("aspect_min", dim::kNone, p.aspect_min, Bounds::open_closed(0, 1));
    p.aspect_max = t.number("aspect_max", dim::kNone, p.aspect_max, Bounds::open_closed(0, 1));
    if (p.aspect_max < p.aspect_min) t.fail("aspect_max", "must be >= aspect_min");
    p.blockiness_min = t.number("blockiness_min", dim::kNone, p.blockiness_min, Bounds::closed(2, 50));
    p.blockiness_max = t.number("blockiness_max", dim::kNone, p.blockiness_max, Bounds::closed(2, 50));
    if (p.blockiness_max < p.blockiness_min) t.fail("blockiness_max", "must be >= blockiness_min");
    p.spheres_of_equal_volume = t.boolean("spheres_of_equal_volume", false);
  }
  if (t.has("region_min") || t.has("region_max")) {
    p.region_min = t.vec3("region_min", dim::kLength, std::nullopt);
    p.region_max = t.vec3("region_max", dim::kLength, std::nullopt);
    if (((*p.region_max - *p.region_min).array() <= 0).any())
      t.fail("region_max", "must exceed region_min in every coordinate");
  }
  p.coarse_grain = t.number("coarse_grain", dim::kNone, 1.0, Bounds::closed(1, 10));
  if (p.coarse_grain != 1.0) {
    if (!p.from.empty()) t.fail("coarse_grain", "a settled bed (particles.from) keeps the grains it holds");
    const double f = p.coarse_grain;
    p.radius_min *= f, p.radius_max *= f, p.major_axis_min *= f, p.major_axis_max *= f;
    if (p.count) p.count = std::max<std::int64_t>(1, std::llround(static_cast<double>(*p.count) / (f * f * f)));
  }
  p.settle_time = t.number("settle_time", dim::kTime, p.settle_time, Bounds::non_negative());
  p.settle_speed = t.number("settle_speed", dim::kVelocity, p.settle_speed, Bounds::positive());
  t.finish();
  return p;
}

WallDef read_wall(TableReader& t, const std::string& file) {
  WallDef w;
  w.type = t.string("type", std::nullopt, {"plane", "cylinder", "mesh"});
  w.name = t.string("name", w.type);
  if (w.type == "plane") {
    w.point = t.vec3("point", dim::kLength, Vec3::Zero());
    w.normal = t.vec3("normal", dim::kNone, std::nullopt);
    if (w.normal.norm() < 1e-12) t.fail("normal", "must be a non-zero vector");
  } else if (w.type == "cylinder") {
    w.origin = t.vec3("origin", dim::kLength, Vec3::Zero());
    w.axis = t.vec3("axis", dim::kNone, Vec3::UnitZ());
    if (w.axis.norm() < 1e-12) t.fail("axis", "must be a non-zero vector");
    w.radius = t.number("radius", dim::kLength, std::nullopt, Bounds::positive());
    w.length = t.number("length", dim::kLength, std::nullopt, Bounds::positive());
    w.capped = t.boolean("capped", true);
  } else {
    w.file = resolve(file, t.string("file", std::nullopt));
    if (!fs::exists(w.file)) t.fail("file", "mesh file not found: " + w.file);
    // Metres per STL unit, so a length: an STL drawn in millimetres takes scale = "1 mm".
    w.scale = t.number("scale", dim::kLength, 1.0, Bounds::positive());
    w.translate = t.vec3("translate", dim::kLength, Vec3::Zero());
  }
  w.velocity = t.vec3("velocity", dim::kVelocity, Vec3::Zero());
  w.angular_velocity = t.vec3("angular_velocity", dim::kAngularVelocity, Vec3::Zero());
  t.finish();
  return w;
}

// The transition arc must fit on the track and be wide enough for the container to roll inside
// it (a narrower arc is bridged by the container, which then meets a sharp corner).
void check_transition(const Scenario& s) {
  rigid::RampGeometry track;
  track.angle = s.ramp.angle_deg * kPi / 180.0;
  track.transition_radius = s.ramp.transition_radius;
  if (track.transition_radius == 0) return;
  const double half = track.transition_half_length();
  auto fail = [&](const std::string& problem) {
    throw_key_error(s.file, "ramp.transition_radius", number_text(track.transition_radius), problem);
  };
  if (track.transition_radius < s.container.outer_radius)
    fail("an arc narrower than container.outer_radius = " + number_text(s.container.outer_radius) +
         " m is bridged by the container (a sharp corner): use 0 or at least the outer radius");
  if (half > s.ramp.length)
    fail("the arc starts " + number_text(half) + " m up the ramp, beyond ramp.length = " + number_text(s.ramp.length) + " m");
  if (half > s.floor.length)
    fail("the arc ends " + number_text(half) + " m along the floor, beyond floor.length = " + number_text(s.floor.length) + " m");
}

void read_rigid(TableReader& root, Scenario& s, const std::string& file) {
  if (root.has_table("ramp")) {
    TableReader t = root.table("ramp");
    s.ramp.present = true;
    s.ramp.angle_deg = t.number("angle_deg", dim::kAngle, s.ramp.angle_deg, Bounds::closed(0, 80));
    s.ramp.length = t.number("length", dim::kLength, s.ramp.length, Bounds::positive());
    s.ramp.friction = t.number("friction", dim::kNone, s.ramp.friction, Bounds::non_negative());
    s.ramp.restitution = t.number("restitution", dim::kNone, s.ramp.restitution, Bounds::closed(0, 1));
    s.ramp.transition_radius = t.number("transition_radius", dim::kLength, s.ramp.transition_radius, Bounds::non_negative());
    t.finish();
  }
  if (root.has_table("floor")) {
    TableReader t = root.table("floor");
    s.floor.length = t.number("length", dim::kLength, s.floor.length, Bounds::positive());
    t.finish();
  }
  if (root.has_table("container")) {
    TableReader t = root.table("container");
    ContainerDef& c = s.container;
    c.present = true;
    c.inner_radius = t.number("inner_radius", dim::kLength, c.inner_radius, Bounds::positive());
    c.inner_length = t.number("inner_length", dim::kLength, c.inner_length, Bounds::positive());
    c.wall_thickness = t.optional_number("wall_thickness", dim::kLength, Bounds::positive());
    // With a wall thickness the outer radius follows from it unless it is given too.
    const double outer_default = c.wall_thickness ? c.inner_radius + *c.wall_thickness : c.outer_radius;
    c.outer_radius = t.number("outer_radius", dim::kLength, outer_default, Bounds::positive());
    if (c.outer_radius < c.inner_radius) t.fail("outer_radius", "must be >= inner_radius");
    if (c.wall_thickness && std::abs(c.outer_radius - c.inner_radius - *c.wall_thickness) > 1e-9)
      t.fail("outer_radius", "must equal inner_radius + wall_thickness");
    c.mass = t.optional_number("mass", dim::kMass, Bounds::positive());
    c.inertia = t.optional_number("inertia", dim::kInertia, Bounds::positive());
    c.density = t.optional_number("density", dim::kDensity, Bounds::positive());
    if (!c.mass && !(c.wall_thickness && c.density))
      t.fail("mass", "give 'mass' (and optionally 'inertia'), or 'wall_thickness' and 'density'");
    c.rolling_resistance = t.number("rolling_resistance", dim::kLength, c.rolling_resistance, Bounds::non_negative());
    c.start_distance = t.optional_number("start_distance", dim::kLength, Bounds::non_negative());
    c.start_height = t.optional_number("start_height", dim::kLength, Bounds::non_negative());
    if (c.start_distance && c.start_height) t.fail("start_height", "give start_distance or start_height, not both");
    c.mesh = resolve(file, t.string("mesh", ""));
    if (!c.mesh.empty() && !fs::exists(c.mesh)) t.fail("mesh", "mesh file not found: " + c.mesh);
    c.frozen_fill = t.boolean("frozen_fill", false);
    t.finish();
  }
  if (root.has_table("motion")) {
    TableReader t = root.table("motion");
    s.motion.mode = t.string("mode", "free", {"free", "prescribed"});
    s.motion.kinematics = resolve(file, t.string("kinematics", ""));
    if (s.motion.mode == "prescribed" && s.motion.kinematics.empty())
      t.fail("kinematics", "prescribed motion needs a kinematics CSV file (t, vx, vy, omega)");
    if (!s.motion.kinematics.empty() && !fs::exists(s.motion.kinematics))
      t.fail("kinematics", "file not found: " + s.motion.kinematics);
    s.motion.substeps = static_cast<int>(t.integer("substeps", 1, 1, 100000));
    t.finish();
  }
  if (root.has_table("stop")) {
    TableReader t = root.table("stop");
    s.stop.speed = t.number("speed", dim::kVelocity, s.stop.speed, Bounds::positive());
    s.stop.spin = t.number("spin", dim::kAngularVelocity, s.stop.spin, Bounds::positive());
    s.stop.hold = t.number("hold", dim::kTime, s.stop.hold, Bounds::non_negative());
    s.stop.amplitude = t.number("amplitude", dim::kLength, s.stop.amplitude, Bounds::non_negative());
    s.stop.window = t.number("window", dim::kTime, s.stop.window, Bounds::positive());
    s.stop.end_run = t.boolean("end_run", s.stop.end_run);
    t.finish();
  }
  if (s.container.frozen_fill && s.motion.mode == "prescribed")
    throw_key_error(file, "container.frozen_fill", "true",
                    "glues the fill to a free-rolling container; motion.mode = \"prescribed\" moves it along a trace");
  if ((s.ramp.present || root.has_table("floor") || s.motion.mode == "prescribed") && !s.container.present)
    throw InputError(file + ": [ramp], [floor] and [motion] need a [container]");
  if (s.container.present && s.motion.mode == "free" && !s.ramp.present)
    throw InputError(file + ": a free-rolling [container] needs a [ramp]");
  if (s.ramp.present) check_transition(s);
}

}  // namespace

namespace {
// A value as one line of text; a number as the shortest text that reads back as the same double
// (0.7, not 0.69999999999999996).
std::string value_text(const toml::node& node) {
  std::ostringstream o;
  if (const auto* f = node.as_floating_point()) {
    char buf[32];
    o << std::string_view(buf, std::to_chars(buf, buf + sizeof buf, f->get()).ptr - buf);
  } else {
    node.visit([&](const auto& v) { o << v; });
  }
  std::string text = o.str();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

void flatten(const toml::node& node, const std::string& key, std::vector<std::pair<std::string, std::string>>& out) {
  if (const toml::table* t = node.as_table()) {
    for (const auto& [k, v] : *t) flatten(v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), out);
  } else if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten(*a->get(i), key + "." + std::to_string(i), out);
  } else {
    out.emplace_back(key, value_text(node));
  }
}

std::vector<std::pair<std::string, std::string>> state_keys(const toml::table& root) {
  std::vector<std::pair<std::string, std::string>> all, kept;
  flatten(root, "", all);
  for (auto& [k, v] : all)
    if (k.rfind("output.", 0) != 0 && k.rfind("reference.", 0) != 0 && k != "simulation.t_end" && k != "stop.end_run") kept.emplace_back(k, v);
  std::sort(kept.begin(), kept.end());
  return kept;
}
// Keys accepted by their table but without effect in this scenario, named with their values and
// the reason (one warning per reason), so that a value a user set is never silently dropped.
void note_ignored_keys(const toml::table& root, Scenario& s) {
  auto ignored = [&](const std::vector<std::string>& keys, const std::string& why) {
    std::string given;
    for (const std::string& key : keys) {
      const toml::node* n = root.at_path(key).node();
      if (!n) continue;
      given += (given.empty() ? "" : ", ") + (n->is_table() ? "[" + key + "]" : key + " = " + value_text(*n));
    }
    if (!given.empty()) s.warnings.push_back(s.file + ": ignored: " + given + ": " + why);
  };
  if (!s.population.from.empty()) {
    std::vector<std::string> generator;
    for (const char* k : {"shape", "count", "fill", "packing_fraction", "density", "seed", "radius", "radius_min",
                          "radius_max", "major_axis_min", "major_axis_max", "major_axis_is", "aspect_min", "aspect_max",
                          "blockiness_min", "blockiness_max", "spheres_of_equal_volume", "coarse_grain", "region_min", "region_max",
                          "settle_time", "settle_speed", "save_settled"})
      generator.push_back(std::string("particles.") + k);
    ignored(generator, "the grains come from the settled bed particles.from = " + s.population.from);
  } else if (s.population.present && s.population.settle_time == 0) {
    ignored({"particles.save_settled"}, "particles.settle_time = 0: the bed is not settled");
  }
  if (s.container.mass)
    ignored({"container.density"}, "container.mass is given (the inertia comes from 'inertia', else m R_outer^2)");
  if (s.motion.mode == "prescribed")
    ignored({"motion.substeps", "container.rolling_resistance", "ramp.friction", "ramp.restitution"},
            "motion.mode = \"prescribed\" moves the container along its kinematics trace");
  else
    ignored({"motion.kinematics"}, "motion.mode = \"free\": the container rolls under its own dynamics");
  if (!s.container.present) ignored({"stop", "reference"}, "the scenario has no [container]");
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file,
                        const std::vector<Override>& overrides) {
  toml::table root_table;
  try {
    root_table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << file << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw InputError(o.str());
  }
  for (const Override& o : overrides) apply_override(root_table, o, file);

  Scenario s;
  std::vector<std::string> set_keys;
  for (const Override& o : overrides) set_keys.push_back(o.key);
  s.fidelity = apply_fidelity(root_table, file, set_keys);
  if (!s.fidelity.level.empty()) {
    const LevelBand band = level_band(s.fidelity.level, bands_file_for(fs::path(file).stem().string()));
    s.fidelity.band_json = band.json, s.fidelity.band_text = band.text, s.fidelity.band_source = band.source;
  }
  s.state_keys = state_keys(root_table);
  s.file = file;
  s.name = fs::path(file).stem().string();
  TableReader root(file, root_table, "");

  if (root.has_table("simulation")) {
    TableReader t = root.table("simulation");
    SimulationDef& d = s.simulation;
    t.string("fidelity", "", fidelity_levels());  // applied above (apply_fidelity)
    d.dt = t.optional_number("dt", dim::kTime, Bounds::positive());
    if (d.dt && t.has("dt_fraction")) t.fail("dt_fraction", "give either 'dt' or 'dt_fraction', not both");
    d.dt_fraction = t.number("dt_fraction", dim::kNone, d.dt_fraction, Bounds::open_closed(0, 1));
    d.t_end = t.number("t_end", dim::kTime, d.t_end, Bounds::positive());
    d.gravity = t.vec3("gravity", dim::kAcceleration, d.gravity);
    d.skin = t.number("skin", dim::kLength, 0.0, Bounds::non_negative());
    d.contact_carry_steps = t.integer("contact_carry_steps", d.contact_carry_steps, 0, 100);
    d.contact_carry_motion = t.number("contact_carry_motion", dim::kNone, d.contact_carry_motion, Bounds::open_closed(0, 0.1));
    d.instability_threshold =
        t.number("instability_threshold", dim::kNone, d.instability_threshold, Bounds::positive());
    t.finish();
  }
  if (root.has_table("contact")) {
    TableReader t = root.table("contact");
    s.particle_law = read_law(t, dem::ContactLaw{});
    s.wall_law = s.particle_law;
    if (t.has_table("wall")) {
      TableReader w = t.table("wall");
      s.wall_law = read_law(w, s.particle_law);
      w.finish();
    }
    t.finish();
  }
  for (TableReader& t : root.array_of_tables("particle")) s.particles.push_back(read_particle(t));
  if (root.has_table("particles")) {
    TableReader t = root.table("particles");
    s.population = read_population(t, file);
  }
  for (TableReader& t : root.array_of_tables("wall")) s.walls.push_back(read_wall(t, file));
  if (root.has_table("output")) {
    TableReader t = root.table("output");
    s.output.dir = t.string("dir", "");
    s.output.series_every = t.number("series_every", dim::kTime, s.output.series_every, Bounds::positive());
    s.output.snapshot_every = t.number("snapshot_every", dim::kTime, 0.0, Bounds::non_negative());
    s.output.progress_every = t.number("progress_every", dim::kTime, 2.0, Bounds::positive());
    s.output.checkpoint_every = t.number("checkpoint_every", dim::kTime, 0.0, Bounds::non_negative());
    s.output.sphere_orientation = t.boolean("sphere_orientation", true);
    t.finish();
  }
  read_rigid(root, s, file);
  if (root.has_table("reference")) {
    TableReader t = root.table("reference");
    s.reference.stop_time = t.optional_number("stop_time", dim::kTime, Bounds::positive());
    s.reference.source = t.string("source", "the experiment");
    t.finish();
  }
  root.finish();
  note_ignored_keys(root_table, s);
  if (s.particles.empty() && !s.population.present && !s.container.present && s.walls.empty())
    throw InputError(file + ": the scenario has no particles and no walls");
  return s;
}

Scenario load_scenario(const std::string& file, const std::vector<Override>& overrides) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot read the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), file, overrides);
}

}  // namespace drumroll
