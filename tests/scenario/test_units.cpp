// Every scenario key that takes a quantity, with the units it accepts and the ones it refuses. A
// unit string must give the very double its plain number gives (SI; degrees for *_deg keys), so a
// scenario written in millimetres runs exactly as one written in metres; a unit of another
// dimension is refused, naming the file, the key and the value.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// What a key's value is. The spelling is the source's dim:: constant (the coverage test below
// compares the two); kAngle keys are the *_deg ones, whose plain number is in degrees.
enum class Kind { kNone, kLength, kMass, kTime, kVelocity, kAcceleration, kAngle, kAngularVelocity,
                  kStiffness, kDensity, kInertia };

const std::map<Kind, std::string>& kind_names() {
  static const std::map<Kind, std::string> names = {
      {Kind::kNone, "kNone"}, {Kind::kLength, "kLength"}, {Kind::kMass, "kMass"}, {Kind::kTime, "kTime"},
      {Kind::kVelocity, "kVelocity"}, {Kind::kAcceleration, "kAcceleration"}, {Kind::kAngle, "kAngle"},
      {Kind::kAngularVelocity, "kAngularVelocity"}, {Kind::kStiffness, "kStiffness"},
      {Kind::kDensity, "kDensity"}, {Kind::kInertia, "kInertia"}};
  return names;
}

struct Spelling {
  std::string with_unit;  // as written in a string value
  std::string plain;      // the same value as a bare TOML number
};

// Accepted spellings per kind. Values with a factor of pi were computed to 80 digits (Python
// decimal) and rounded once to double: the digits here are that double's shortest form.
const std::vector<Spelling>& accepted(Kind k) {
  static const std::map<Kind, std::vector<Spelling>> table = {
      {Kind::kNone, {}},
      {Kind::kLength, {{"37.5 mm", "0.0375"}, {"3.75 cm", "0.0375"}, {"0.0375 m", "0.0375"},
                       {"37500 um", "0.0375"}, {"37500 \xC2\xB5m", "0.0375"}, {"3.75e-5 km", "0.0375"},
                       {"0.6 mm", "0.6e-3"}, {"12.3 mm", "0.0123"}, {"2.5e2 um", "2.5e-4"}}},
      {Kind::kMass, {{"250 g", "0.25"}, {"0.25 kg", "0.25"}, {"250000 mg", "0.25"}, {"1.7 g", "0.0017"}}},
      {Kind::kTime, {{"5 us", "5e-6"}, {"5 \xC2\xB5s", "5e-6"}, {"20 ms", "0.02"}, {"250 ns", "2.5e-7"},
                     {"0.5 s", "0.5"}, {"2 min", "120"}, {"0.1 min", "6"}, {"1.5 h", "5400"},
                     {"2.5 us", "2.5e-6"}}},
      {Kind::kVelocity, {{"5 mm/s", "0.005"}, {"0.5 m/s", "0.5"}, {"18 km/h", "5"}, {"3 cm/min", "0.0005"},
                         {"20 um/s", "2e-5"}, {"1 m s^-1", "1"}}},
      {Kind::kAcceleration, {{"-9.81 m/s^2", "-9.81"}, {"-981 cm/s^2", "-9.81"}, {"-9810 mm/s2", "-9.81"},
                             {"-9.81 N/kg", "-9.81"}}},
      {Kind::kAngle, {{"20 deg", "20"}, {"30 deg", "30"}, {"0.0625 rev", "22.5"}, {"0.1 rev", "36"},
                      {"0.5 rad", "28.64788975654116"}, {"1 rad", "57.29577951308232"},
                      {"0.35 rad", "20.053522829578814"}}},
      {Kind::kAngularVelocity, {{"2 rad/s", "2"}, {"1 Hz", "6.283185307179586"}, {"60 rpm", "6.283185307179586"},
                                {"30 rpm", "3.141592653589793"}, {"180 deg/s", "3.141592653589793"},
                                {"0.5 rev/s", "3.141592653589793"}, {"0.25 Hz", "1.5707963267948966"},
                                {"90 deg/s", "1.5707963267948966"}, {"1 deg/s", "0.017453292519943295"},
                                {"120 rpm", "12.566370614359172"}, {"2.5 rpm", "0.26179938779914946"},
                                {"7 deg/s", "0.12217304763960307"}, {"3 rad/min", "0.05"}}},
      {Kind::kStiffness, {{"0.6 kN/m", "600"}, {"600 N/m", "600"}, {"0.6 N/mm", "600"}, {"600 kg/s^2", "600"},
                          {"6 mN/mm", "6"}, {"1.5 kN/m", "1500"}}},
      {Kind::kDensity, {{"1.6 g/cm^3", "1600"}, {"1600 kg/m^3", "1600"}, {"1.6 mg/mm^3", "1600"},
                        {"2.5 g/cm3", "2500"}, {"1.25 g/cm^3", "1250"}}},
      {Kind::kInertia, {{"2.5 g m^2", "0.0025"}, {"25 kg cm^2", "0.0025"}, {"0.0025 kg*m^2", "0.0025"},
                        {"2500 g cm^2", "2.5e-4"}}},
  };
  return table.at(k);
}

// One string of each dimension a key may be handed by mistake; each key refuses all but its own
// (nullopt: of no key's dimension).
const std::vector<std::pair<std::optional<Kind>, std::string>>& samples() {
  static const std::vector<std::pair<std::optional<Kind>, std::string>> s = {
      {Kind::kLength, "5 mm"},         {Kind::kMass, "5 g"},          {Kind::kTime, "5 ms"},
      {Kind::kVelocity, "5 m/s"},      {Kind::kAcceleration, "5 m/s^2"}, {Kind::kAngle, "5 deg"},
      {Kind::kAngle, "5 rad"},         {Kind::kAngularVelocity, "5 rad/s"}, {Kind::kAngularVelocity, "5 Hz"},
      {Kind::kAngularVelocity, "5 rpm"}, {Kind::kStiffness, "5 N/m"},  {Kind::kDensity, "5 kg/m^3"},
      {Kind::kInertia, "5 kg m^2"},
      // Of no key's dimension: a rate (not an angular velocity: say rad/s or Hz), a force, an energy.
      {std::nullopt, "5 /s"},          {std::nullopt, "5 N"},         {std::nullopt, "5 J"},
  };
  return s;
}

const std::string kPlane = "[[wall]]\ntype = \"plane\"\nnormal = [0, 1, 0]\n";
const std::string kSphere = "[[particle]]\nradius = 1e-3\ndensity = 1600\nposition = [0, 0, 0]\n";
const std::string kRig = "[ramp]\n[container]\nmass = 1\n";  // a free-rolling container
const std::string kRigRamp = "[container]\nmass = 1\n[ramp]\n";  // the same, [ramp] open
const std::string kSpheres = "[particles]\ncount = 10\nradius = 1e-3\n";
const std::string kQuadrics = "[particles]\nshape = \"superquadric\"\ncount = 10\n";

std::string stl_file() {
  const fs::path p = fs::temp_directory_path() / "drumroll_units_wall.stl";
  std::ofstream(p) << "solid w\nendsolid w\n";  // read_wall only checks that the file exists
  return p.string();
}

struct Key {
  std::string path;      // as the error message names it
  Kind kind;
  std::string scenario;  // '@' stands for the value
  std::function<double(const Scenario&)> get;
  std::string plain = "";  // kNone keys: a valid bare number
};

std::vector<Key> keys() {
  const std::string mesh = "[[wall]]\ntype = \"mesh\"\nfile = \"" + stl_file() + "\"\n";
  const std::string cylinder = "[[wall]]\ntype = \"cylinder\"\nradius = 0.05\nlength = 0.1\n";
  const std::string quadric = "[[particle]]\nshape = \"superquadric\"\nhalf_axes = [1e-3, 1e-3, 1e-3]\nblockiness = 3\n"
                              "density = 1600\nposition = [0, 0, 0]\n";
  const std::string particle = "[[particle]]\nradius = 1e-3\ndensity = 1600\nposition = [0, 0, 0]\n";
  const auto in_particle = [&](const std::string& key, const std::string& value) {
    std::string p = particle;
    const auto at = p.find(key + " = ");
    if (at == std::string::npos) return p + key + " = " + value + "\n";
    return p.replace(at, p.find('\n', at) - at, key + " = " + value);
  };
  using S = const Scenario&;
  return {
      {"simulation.dt", Kind::kTime, "[simulation]\ndt = @\n" + kSphere, [](S s) { return *s.simulation.dt; }},
      {"simulation.dt_fraction", Kind::kNone, "[simulation]\ndt_fraction = @\n" + kSphere,
       [](S s) { return s.simulation.dt_fraction; }, "0.1"},
      {"simulation.t_end", Kind::kTime, "[simulation]\nt_end = @\n" + kSphere, [](S s) { return s.simulation.t_end; }},
      {"simulation.gravity", Kind::kAcceleration, "[simulation]\ngravity = [0, @, 0]\n" + kSphere,
       [](S s) { return s.simulation.gravity.y(); }},
      {"simulation.skin", Kind::kLength, "[simulation]\nskin = @\n" + kSphere, [](S s) { return s.simulation.skin; }},
      {"simulation.contact_carry_motion", Kind::kNone, "[simulation]\ncontact_carry_motion = @\n" + kSphere,
       [](S s) { return s.simulation.contact_carry_motion; }, "0.05"},
      {"simulation.instability_threshold", Kind::kNone, "[simulation]\ninstability_threshold = @\n" + kSphere,
       [](S s) { return s.simulation.instability_threshold; }, "0.3"},
      {"contact.k_n", Kind::kStiffness, "[contact]\nk_n = @\n" + kSphere, [](S s) { return s.particle_law.k_n; }},
      {"contact.k_t", Kind::kStiffness, "[contact]\nk_t = @\n" + kSphere, [](S s) { return s.particle_law.k_t; }},
      {"contact.restitution", Kind::kNone, "[contact]\nrestitution = @\n" + kSphere,
       [](S s) { return s.particle_law.restitution; }, "0.5"},
      {"contact.friction", Kind::kNone, "[contact]\nfriction = @\n" + kSphere, [](S s) { return s.particle_law.friction; }, "0.3"},
      {"contact.tangential_damping_ratio", Kind::kNone, "[contact]\ntangential_damping_ratio = @\n" + kSphere,
       [](S s) { return s.particle_law.tangential_damping_ratio; }, "0.5"},
      {"contact.wall.k_n", Kind::kStiffness, "[contact]\n[contact.wall]\nk_n = @\n" + kSphere, [](S s) { return s.wall_law.k_n; }},
      {"contact.wall.k_t", Kind::kStiffness, "[contact]\n[contact.wall]\nk_t = @\n" + kSphere, [](S s) { return s.wall_law.k_t; }},
      {"contact.wall.friction", Kind::kNone, "[contact]\n[contact.wall]\nfriction = @\n" + kSphere,
       [](S s) { return s.wall_law.friction; }, "0.3"},
      {"particle[0].radius", Kind::kLength, in_particle("radius", "@"), [](S s) { return s.particles[0].radius; }},
      {"particle[0].half_axes", Kind::kLength, std::regex_replace(quadric, std::regex("half_axes = .*"), "half_axes = [1e-3, @, 1e-3]"),
       [](S s) { return s.particles[0].half_axes.y(); }},
      {"particle[0].blockiness", Kind::kNone, std::regex_replace(quadric, std::regex("blockiness = 3"), "blockiness = @"),
       [](S s) { return s.particles[0].blockiness; }, "4"},
      {"particle[0].density", Kind::kDensity, in_particle("density", "@"), [](S s) { return s.particles[0].density; }},
      {"particle[0].position", Kind::kLength, in_particle("position", "[0, 0, @]"), [](S s) { return s.particles[0].position.z(); }},
      {"particle[0].velocity", Kind::kVelocity, in_particle("velocity", "[@, 0, 0]"), [](S s) { return s.particles[0].velocity.x(); }},
      {"particle[0].angular_velocity", Kind::kAngularVelocity, in_particle("angular_velocity", "[0, 0, @]"),
       [](S s) { return s.particles[0].angular_velocity.z(); }},
      {"particle[0].orientation", Kind::kNone, in_particle("orientation", "[@, 0, 0, 0]"),
       [](S s) { return s.particles[0].orientation.w(); }, "1"},
      {"particles.fill", Kind::kNone, "[particles]\nfill = @\nradius = 1e-3\n" + kPlane, [](S s) { return *s.population.fill; }, "0.3"},
      {"particles.packing_fraction", Kind::kNone, kSpheres + "packing_fraction = @\n" + kPlane,
       [](S s) { return s.population.packing_fraction; }, "0.5"},
      {"particles.density", Kind::kDensity, kSpheres + "density = @\n" + kPlane, [](S s) { return s.population.density; }},
      {"particles.radius", Kind::kLength, "[particles]\ncount = 10\nradius = @\n" + kPlane, [](S s) { return s.population.radius_min; }},
      {"particles.radius_min", Kind::kLength, "[particles]\ncount = 10\nradius_min = @\nradius_max = 1\n" + kPlane,
       [](S s) { return s.population.radius_min; }},
      {"particles.radius_max", Kind::kLength, "[particles]\ncount = 10\nradius_min = 1e-9\nradius_max = @\n" + kPlane,
       [](S s) { return s.population.radius_max; }},
      {"particles.major_axis_min", Kind::kLength, kQuadrics + "major_axis_min = @\nmajor_axis_max = 1\n" + kPlane,
       [](S s) { return s.population.major_axis_min; }},
      {"particles.major_axis_max", Kind::kLength, kQuadrics + "major_axis_min = 1e-9\nmajor_axis_max = @\n" + kPlane,
       [](S s) { return s.population.major_axis_max; }},
      {"particles.coarse_grain", Kind::kNone, kSpheres + "coarse_grain = @\n" + kPlane,
       [](S s) { return s.population.coarse_grain; }, "1.5"},
      {"particles.aspect_min", Kind::kNone, kQuadrics + "aspect_min = @\n" + kPlane, [](S s) { return s.population.aspect_min; }, "0.9"},
      {"particles.aspect_max", Kind::kNone, kQuadrics + "aspect_max = @\n" + kPlane, [](S s) { return s.population.aspect_max; }, "0.9"},
      {"particles.blockiness_min", Kind::kNone, kQuadrics + "blockiness_min = @\n" + kPlane,
       [](S s) { return s.population.blockiness_min; }, "3"},
      {"particles.blockiness_max", Kind::kNone, kQuadrics + "blockiness_max = @\n" + kPlane,
       [](S s) { return s.population.blockiness_max; }, "3"},
      {"particles.region_min", Kind::kLength, kSpheres + "region_min = [0, @, 0]\nregion_max = [10, 10, 10]\n" + kPlane,
       [](S s) { return s.population.region_min->y(); }},
      {"particles.region_max", Kind::kLength, kSpheres + "region_min = [-10, -10, -10]\nregion_max = [0, @, 0]\n" + kPlane,
       [](S s) { return s.population.region_max->y(); }},
      {"particles.settle_time", Kind::kTime, kSpheres + "settle_time = @\n" + kPlane, [](S s) { return s.population.settle_time; }},
      {"particles.settle_speed", Kind::kVelocity, kSpheres + "settle_speed = @\n" + kPlane, [](S s) { return s.population.settle_speed; }},
      {"wall[0].point", Kind::kLength, kPlane + "point = [0, @, 0]\n", [](S s) { return s.walls[0].point.y(); }},
      {"wall[0].normal", Kind::kNone, "[[wall]]\ntype = \"plane\"\nnormal = [@, 1, 0]\n", [](S s) { return s.walls[0].normal.x(); }, "0.5"},
      {"wall[0].origin", Kind::kLength, cylinder + "origin = [@, 0, 0]\n", [](S s) { return s.walls[0].origin.x(); }},
      {"wall[0].axis", Kind::kNone, cylinder + "axis = [0, @, 1]\n", [](S s) { return s.walls[0].axis.y(); }, "0.5"},
      {"wall[0].radius", Kind::kLength, "[[wall]]\ntype = \"cylinder\"\nradius = @\nlength = 0.1\n", [](S s) { return s.walls[0].radius; }},
      {"wall[0].length", Kind::kLength, "[[wall]]\ntype = \"cylinder\"\nradius = 0.05\nlength = @\n", [](S s) { return s.walls[0].length; }},
      {"wall[0].scale", Kind::kLength, mesh + "scale = @\n", [](S s) { return s.walls[0].scale; }},
      {"wall[0].translate", Kind::kLength, mesh + "translate = [0, 0, @]\n", [](S s) { return s.walls[0].translate.z(); }},
      {"wall[0].velocity", Kind::kVelocity, kPlane + "velocity = [@, 0, 0]\n", [](S s) { return s.walls[0].velocity.x(); }},
      {"wall[0].angular_velocity", Kind::kAngularVelocity, cylinder + "angular_velocity = [0, 0, @]\n",
       [](S s) { return s.walls[0].angular_velocity.z(); }},
      {"ramp.angle_deg", Kind::kAngle, kRigRamp + "angle_deg = @\n", [](S s) { return s.ramp.angle_deg; }},
      {"ramp.transition_radius", Kind::kLength,
       "[container]\nmass = 1\ninner_radius = 1e-4\nouter_radius = 1e-4\n[ramp]\ntransition_radius = @\n",
       [](S s) { return s.ramp.transition_radius; }},
      {"ramp.length", Kind::kLength, kRigRamp + "length = @\n", [](S s) { return s.ramp.length; }},
      {"ramp.friction", Kind::kNone, kRigRamp + "friction = @\n", [](S s) { return s.ramp.friction; }, "0.3"},
      {"ramp.restitution", Kind::kNone, kRigRamp + "restitution = @\n", [](S s) { return s.ramp.restitution; }, "0.3"},
      {"floor.length", Kind::kLength, kRig + "[floor]\nlength = @\n", [](S s) { return s.floor.length; }},
      {"container.inner_radius", Kind::kLength, "[ramp]\n[container]\nmass = 1\nouter_radius = 1\ninner_radius = @\n",
       [](S s) { return s.container.inner_radius; }},
      {"container.inner_length", Kind::kLength, kRig + "inner_length = @\n", [](S s) { return s.container.inner_length; }},
      {"container.wall_thickness", Kind::kLength, "[ramp]\n[container]\ndensity = 1000\nwall_thickness = @\n",
       [](S s) { return *s.container.wall_thickness; }},
      {"container.outer_radius", Kind::kLength, kRig + "inner_radius = 1e-4\nouter_radius = @\n", [](S s) { return s.container.outer_radius; }},
      {"container.mass", Kind::kMass, "[ramp]\n[container]\nmass = @\n", [](S s) { return *s.container.mass; }},
      {"container.inertia", Kind::kInertia, kRig + "inertia = @\n", [](S s) { return *s.container.inertia; }},
      {"container.density", Kind::kDensity, "[ramp]\n[container]\nwall_thickness = 0.002\ndensity = @\n",
       [](S s) { return *s.container.density; }},
      {"container.rolling_resistance", Kind::kLength, kRig + "rolling_resistance = @\n",
       [](S s) { return s.container.rolling_resistance; }},
      {"container.start_distance", Kind::kLength, kRig + "start_distance = @\n", [](S s) { return *s.container.start_distance; }},
      {"container.start_height", Kind::kLength, kRig + "start_height = @\n", [](S s) { return *s.container.start_height; }},
      {"stop.speed", Kind::kVelocity, kRig + "[stop]\nspeed = @\n", [](S s) { return s.stop.speed; }},
      {"stop.spin", Kind::kAngularVelocity, kRig + "[stop]\nspin = @\n", [](S s) { return s.stop.spin; }},
      {"stop.hold", Kind::kTime, kRig + "[stop]\nhold = @\n", [](S s) { return s.stop.hold; }},
      {"stop.amplitude", Kind::kLength, kRig + "[stop]\namplitude = @\n", [](S s) { return s.stop.amplitude; }},
      {"stop.window", Kind::kTime, kRig + "[stop]\nwindow = @\n", [](S s) { return s.stop.window; }},
      {"reference.stop_time", Kind::kTime, "[reference]\nstop_time = @\n" + kSphere, [](S s) { return *s.reference.stop_time; }},
      {"output.series_every", Kind::kTime, "[output]\nseries_every = @\n" + kSphere, [](S s) { return s.output.series_every; }},
      {"output.snapshot_every", Kind::kTime, "[output]\nsnapshot_every = @\n" + kSphere, [](S s) { return s.output.snapshot_every; }},
      {"output.progress_every", Kind::kTime, "[output]\nprogress_every = @\n" + kSphere, [](S s) { return s.output.progress_every; }},
      {"output.checkpoint_every", Kind::kTime, "[output]\ncheckpoint_every = @\n" + kSphere,
       [](S s) { return s.output.checkpoint_every; }},
  };
}

Scenario parse_with(const Key& k, const std::string& value) {
  std::string text = k.scenario;
  text.replace(text.find('@'), 1, value);
  return parse_scenario(text, "units.toml");
}

double number(const std::string& literal) { return std::stod(literal); }

// The key's value read from `value`, or nothing (and a failed check) if the scenario is refused:
// every row is tried, so a broken unit shows all the keys it breaks.
std::optional<double> read(const Key& k, const std::string& value) {
  try {
    return k.get(parse_with(k, value));
  } catch (const InputError& e) {
    FAIL_CHECK("refused: " << e.what());
    return std::nullopt;
  }
}

}  // namespace

TEST_CASE("every quantity key reads a unit string as the very double of its plain number", "[scenario]") {
  for (const Key& k : keys()) {
    if (k.kind == Kind::kNone) {
      INFO(k.path << " = " << k.plain);
      const auto plain = read(k, k.plain);
      if (plain) CHECK(*plain == number(k.plain));
      continue;
    }
    REQUIRE(!accepted(k.kind).empty());
    for (const Spelling& u : accepted(k.kind)) {
      INFO(k.path << " = \"" << u.with_unit << "\" against " << u.plain);
      const auto plain = read(k, u.plain), with_unit = read(k, "\"" + u.with_unit + "\"");
      if (!plain || !with_unit) continue;
      INFO(std::setprecision(17) << "read " << *with_unit << " and " << *plain);
      CHECK(*plain == number(u.plain));  // the key reads the field the test looks at
      CHECK(*with_unit == *plain);       // exact: the same double, so the same run
    }
  }
}

TEST_CASE("every quantity key refuses a unit of another dimension naming the file and the key and the value", "[scenario]") {
  for (const Key& k : keys()) {
    for (const auto& [kind, text] : samples()) {
      if (kind == k.kind) continue;
      INFO(k.path << " = \"" << text << "\"");
      try {
        (void)parse_with(k, "\"" + text + "\"");
        FAIL_CHECK("accepted");
      } catch (const InputError& e) {
        INFO(e.what());
        CHECK_THAT(e.what(), Contains("units.toml") && Contains("'" + k.path + "'") && Contains(text));
        CHECK_THAT(e.what(), Contains(k.kind == Kind::kNone ? "has no unit" : "wrong unit"));
      }
    }
  }
}

TEST_CASE("angle and angular velocity keys say which units they take", "[scenario]") {
  Key angle, spin;
  for (const Key& k : keys()) {
    if (k.path == "ramp.angle_deg") angle = k;
    if (k.path == "stop.spin") spin = k;
  }
  CHECK_THROWS_WITH(parse_with(angle, "\"20 mm\""), Contains("expected angle") && Contains("\"20 deg\""));
  CHECK_THROWS_WITH(parse_with(angle, "\"20\""), Contains("missing unit"));
  CHECK_THROWS_WITH(parse_with(angle, "true"), Contains("a number in degrees"));
  CHECK_THROWS_WITH(parse_with(spin, "\"1 /s\""), Contains("got rate [1/s]") && Contains("\"1 Hz\""));
  CHECK_THROWS_WITH(parse_with(spin, "\"1 s\""), Contains("expected angular velocity"));
}

// The table above is only a test of every key if it has every key: each quantity read in
// scenario.cpp (number, optional_number, vec3, numbers with a dim:: constant) must have a row of
// the same dimension, and each row's key must be read so.
TEST_CASE("the unit table covers every quantity key of scenario.cpp", "[scenario]") {
  std::ifstream in(std::string(DRUMROLL_SOURCE_DIR) + "/src/scenario/scenario.cpp");
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string source = ss.str();
  const std::regex read(R"re((?:number|optional_number|vec3|numbers)\(\s*"(\w+)"\s*,\s*dim::(\w+))re");
  std::set<std::pair<std::string, std::string>> in_source, in_table;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), read); it != std::sregex_iterator(); ++it)
    in_source.insert({(*it)[1].str(), (*it)[2].str()});
  for (const Key& k : keys()) in_table.insert({k.path.substr(k.path.rfind('.') + 1), kind_names().at(k.kind)});
  REQUIRE(in_source.size() > 40);  // the pattern still matches the reads
  for (const auto& [key, d] : in_source) {
    INFO("scenario.cpp reads '" << key << "' as dim::" << d);
    CHECK(in_table.count({key, d}) == 1);
  }
  for (const auto& [key, d] : in_table) {
    INFO("the table has '" << key << "' as " << d);
    CHECK(in_source.count({key, d}) == 1);
  }
}
