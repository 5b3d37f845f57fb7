// Fuzzing the input: every key of three scenarios given a wrong type, a negative, zero, NaN, an
// infinity, a huge value and units of the wrong dimension; truncated, empty and binary files.
// Each must be refused with an InputError naming the file (and the key, when it is about one),
// or accepted with a value the scene can be assembled and stepped with (an unstable step is
// reported as such), never another exception or a crash.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "run/check.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

namespace {

const std::string kTrace = DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_kinematics.csv";

// A ramp scene with a generated sphere bed, a prescribed one and a box of explicit super-quadrics.
const std::vector<std::pair<std::string, std::string>> kBases = {
    {"ramp.toml", R"(
[simulation]
dt_fraction = 0.1
t_end = 0.01
skin = 1e-4
[contact]
k_n = 600
restitution = 0.75
friction = 0.7
[contact.wall]
friction = 0.5
[particles]
shape = "sphere"
count = 60
radius_min = 1.4e-3
radius_max = 1.6e-3
density = 1600
seed = 3
settle_time = 0.01
settle_speed = 1e-2
[ramp]
angle_deg = 30
length = 0.5
transition_radius = 0.25
friction = 0.8
restitution = 0.1
[floor]
length = 1.0
[container]
inner_radius = 0.0375
inner_length = 0.2
outer_radius = 0.04
mass = 0.045
inertia = 7.2e-5
rolling_resistance = 3e-4
start_distance = 0.217
[motion]
substeps = 2
[stop]
speed = 5e-3
spin = 0.15
hold = 0.05
amplitude = 3e-3
window = 0.3
end_run = true
[reference]
stop_time = 0.9
source = "the seed"
[output]
series_every = 1e-3
snapshot_every = 0.005
progress_every = 2
checkpoint_every = 0.005
)"},
    {"prescribed.toml", R"(
[simulation]
t_end = 0.01
[particles]
shape = "superquadric"
count = 40
major_axis_min = 1.0e-3
major_axis_max = 1.6e-3
aspect_min = 0.8
aspect_max = 1.0
blockiness_min = 2.5
blockiness_max = 5
settle_time = 0.0
[ramp]
angle_deg = 30
length = 0.5
[container]
wall_thickness = 2.5e-3
density = 1200
start_distance = 0.3
[motion]
mode = "prescribed"
kinematics = ")" + kTrace + R"("
)"},
    {"box.toml", R"(
[simulation]
dt = 1e-6
t_end = 1e-4
gravity = [0, -9.81, 0]
contact_carry_steps = 4
contact_carry_motion = 1e-4
instability_threshold = 0.2
[[particle]]
shape = "superquadric"
half_axes = [1e-3, 0.8e-3, 0.6e-3]
blockiness = 3
density = 1600
position = [0, 0.002, 0]
velocity = [0, -0.1, 0]
angular_velocity = [0, 0, 1]
orientation = [1, 0, 0, 0]
[[particle]]
radius = 1e-3
density = 1600
position = [0.004, 0.002, 0]
[[wall]]
type = "plane"
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
velocity = [0, 0, 0]
[[wall]]
type = "cylinder"
origin = [0, 0, 0]
axis = [0, 1, 0]
radius = 0.02
length = 0.02
capped = false
angular_velocity = [0, 1, 0]
)"},
};

// Mutations of a value, as TOML text for --set.
const std::vector<std::string> kMutations = {"-1", "0", "nan", "inf", "-inf", "1e308", "-1e308", "\"abc\"", "true",
                                             "[1, 2]", "{ a = 1 }", "\"1 kg\"", "\"2 m/s\"", "\"3 s\"", "\"\""};

void flatten(const toml::node& node, const std::string& key, std::vector<std::string>& out) {
  if (const toml::table* t = node.as_table()) {
    for (const auto& [k, v] : *t) flatten(v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), out);
  } else if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten(*a->get(i), key + "." + std::to_string(i), out);
  } else {
    out.push_back(key);
  }
}

const std::string kNotInputError = "NOT AN INPUT ERROR: ";

bool non_finite(const std::string& m) { return m == "nan" || m == "inf" || m == "-inf"; }

// Parses, assembles and takes five steps (check with the shortest burst). Returns the InputError message, or "" if
// accepted; any other exception fails the test.
std::string outcome(const std::string& text, const std::string& file, const std::vector<Override>& o) {
  try {
    const Scenario s = parse_scenario(text, file, o);
    std::ostringstream sink;
    CheckOptions opt;
    opt.burst_seconds = 1e-9;  // the burst's minimum, five steps: the accepted values are stepped too
    check_scenario(s, opt, sink);
    return "";
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return kNotInputError + e.what();
  }
}

}  // namespace

TEST_CASE("fuzz: every key with a wrong type, sign, size, NaN or unit is refused naming it, or assembles", "[scenario]") {
  omp_set_num_threads(1);
  std::size_t refused = 0, accepted = 0;
  for (const auto& [file, text] : kBases) {
    std::vector<std::string> keys;
    flatten(toml::parse(text), "", keys);
    REQUIRE(outcome(text, file, {}) == "");  // each base scenario is good
    for (const std::string& key : keys) {
      // The scalar key and, for a vector, its elements' type: a vector given a scalar is a wrong type.
      for (const std::string& m : kMutations) {
        const std::string message = outcome(text, file, {{key, m}});
        INFO(file << ": " << key << " = " << m << " -> " << (message.empty() ? "accepted" : message));
        CHECK_THAT(message, !Contains(kNotInputError));
        if (message.empty()) {
          ++accepted;
          // Never a non-finite number in a scene that runs. (A string may be a valid string value.)
          CHECK_FALSE(non_finite(m));
        } else {
          ++refused;
          // Names this file (or the file it points to, with this key), and this key, or the table or
          // key the bad value ran into (a container too long to fill names [particles]).
          const std::string leaf = key.substr(key.rfind('.') + 1);
          CHECK((message.find(file) != std::string::npos || message.find(key) != std::string::npos));
          CHECK((message.find(leaf) != std::string::npos ||
                 std::regex_search(message, std::regex(R"(\[[a-z_.]+\]|key '|file)"))));
        }
      }
    }
  }
  INFO(refused << " refused, " << accepted << " accepted");
  CHECK(refused > 10 * accepted);
}

TEST_CASE("fuzz: truncated, empty and binary scenario files are refused naming the file", "[scenario]") {
  const std::string& text = kBases[0].second;
  for (std::size_t cut = 0; cut < text.size(); cut += 7) {
    const std::string message = outcome(text.substr(0, cut), "cut.toml", {});
    // A cut at a line end can leave a shorter, valid scenario; any refusal must name the file.
    CHECK_THAT(message, !Contains(kNotInputError));
    if (!message.empty()) CHECK_THAT(message, Contains("cut.toml"));
  }
  CHECK_THAT(outcome("", "empty.toml", {}), Contains("empty.toml"));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::string bytes(1 + rng() % 400, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    CHECK_THAT(outcome(bytes, "binary.toml", {}), Contains("binary.toml"));
  }
}
