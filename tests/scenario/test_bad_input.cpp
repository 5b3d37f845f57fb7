// Bad input stops with a message naming the file, the key and the value, never a crash.
#include <catch2/catch.hpp>
#include <string>

#include "coupling/motion_factory.hpp"
#include "scenario/input_error.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

namespace {
const std::string kBase = R"(
[simulation]
t_end = 0.01
[[wall]]
type = "cylinder"
radius = 0.01
length = 0.02
)";
const std::string kSphere = R"(
[[particle]]
radius = 0.6e-3
density = 1600
position = [0, 0, 0]
)";

void expect_error(const std::string& toml, const std::vector<std::string>& fragments) {
  try {
    test::scene_from(toml, "bad.toml");
    FAIL("no error for:\n" << toml);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Contains("bad.toml"));
    for (const auto& f : fragments) CHECK_THAT(e.what(), Contains(f));
  }
}
}  // namespace

TEST_CASE("unknown keys are reported with a suggestion", "[scenario]") {
  expect_error(kBase + kSphere + "[contact]\nfricton = 0.3\n", {"contact.fricton", "0.3", "unknown key", "contact.friction"});
  expect_error(kBase + kSphere + "[simulaton]\ndt = 1e-6\n", {"simulaton", "unknown key", "simulation"});
}

TEST_CASE("wrong types and wrong units are refused", "[scenario]") {
  expect_error(kBase + kSphere + "[contact]\nk_n = \"stiff\"\n", {"contact.k_n", "stiff"});
  expect_error(kBase + kSphere + "[contact]\nk_n = true\n", {"contact.k_n", "true", "expected a number"});
  expect_error("[simulation]\ndt = \"5 mm\"\n" + kSphere, {"simulation.dt", "5 mm", "wrong unit", "time"});
  expect_error(kBase + kSphere + "[contact]\nk_n = \"600 N\"\n", {"contact.k_n", "wrong unit", "stiffness"});
  expect_error(kBase + kSphere + "[contact]\nfriction = [1, 2]\n", {"contact.friction", "expected a number"});
  expect_error(kBase + kSphere + "[output]\nsphere_orientation = 1\n", {"output.sphere_orientation", "1", "expected true or false"});
}

TEST_CASE("quantities with units are converted to SI", "[scenario]") {
  const Scenario s = parse_scenario(
      "[simulation]\ndt = \"5 us\"\nt_end = \"20 ms\"\n[contact]\nk_n = \"0.6 kN/m\"\n" + kSphere, "ok.toml");
  CHECK(*s.simulation.dt == Approx(5e-6));
  CHECK(s.simulation.t_end == Approx(0.02));
  CHECK(s.particle_law.k_n == Approx(600));
  CHECK(s.particle_law.k_t == Approx(600 * 2.0 / 7.0));
}

TEST_CASE("non-physical values are refused", "[scenario]") {
  expect_error(kBase + "[[particle]]\nradius = 0.6e-3\ndensity = -1600\nposition = [0,0,0]\n",
               {"particle[0].density", "-1600", "> 0"});
  expect_error(kBase + "[[particle]]\nradius = 0.0\ndensity = 1600\nposition = [0,0,0]\n", {"particle[0].radius", "> 0"});
  expect_error(kBase + kSphere + "[contact]\nk_n = -5\n", {"contact.k_n", "-5", "> 0"});
  expect_error(kBase + kSphere + "[contact]\nrestitution = 0\n", {"contact.restitution", "(0, 1]"});
  expect_error(kBase + kSphere + "[contact]\nrestitution = 1.5\n", {"contact.restitution", "1.5", "(0, 1]"});
  expect_error(kBase + kSphere + "[contact.wall]\nfriction = -0.1\n", {"contact.wall.friction", "-0.1"});
  expect_error(kBase + kSphere + "[stop]\namplitude = -0.002\n", {"stop.amplitude", "-0.002"});
  expect_error(kBase + kSphere + "[stop]\nwindow = 0\n", {"stop.window", "> 0"});
}

TEST_CASE("grains outside the container or in a wall are refused", "[scenario]") {
  expect_error(kBase + "[[particle]]\nradius = 0.6e-3\ndensity = 1600\nposition = [0.02, 0, 0]\n",
               {"particle 0", "outside", "wall 'cylinder'"});
  expect_error(kBase + "[[particle]]\nradius = 0.6e-3\ndensity = 1600\nposition = [0.0097, 0, 0]\n",
               {"particle 0", "overlaps", "wall 'cylinder'"});
}

TEST_CASE("missing files and unreadable scenarios are reported", "[scenario]") {
  expect_error(kBase + kSphere + "[[wall]]\ntype = \"mesh\"\nfile = \"no_such.stl\"\n", {"wall[1].file", "no_such.stl", "not found"});
  CHECK_THROWS_WITH(load_scenario("/nonexistent/scenario.toml"), Contains("/nonexistent/scenario.toml") && Contains("cannot read"));
  expect_error("[simulation\nt_end = 1\n", {"not valid TOML"});
}

TEST_CASE("a step above the stability limit is refused, naming the critical step", "[scenario]") {
  expect_error(kBase + kSphere + "[simulation]\n", {"simulation"});  // duplicate table: invalid TOML
  expect_error(R"(
[simulation]
dt = 1e-3
[[particle]]
radius = 0.6e-3
density = 1600
position = [0, 0, 0]
)", {"simulation.dt", "0.001", "exceeds the critical step"});
}

TEST_CASE("a transition arc that is negative, narrower than the container or does not fit is refused", "[scenario]") {
  const std::string container = R"(
[floor]
length = 1.0
[container]
mass = 0.1
outer_radius = 0.04
start_distance = 0.35
)";
  auto ramp = [](const std::string& radius, double length = 0.4) {
    return "[ramp]\nangle_deg = 30.0\nlength = " + std::to_string(length) + "\ntransition_radius = " + radius + "\n";
  };
  expect_error(ramp("-0.1") + container, {"ramp.transition_radius", "-0.1", "must be >= 0"});
  expect_error(ramp("0.02") + container, {"ramp.transition_radius", "0.02", "container.outer_radius", "bridged"});
  // 30 deg: the arc reaches rho tan(15 deg) = 0.268 rho from the foot along ramp and floor.
  expect_error(ramp("2.0") + container, {"ramp.transition_radius", "2", "ramp.length"});
  expect_error(ramp("4.0", 2.0) + container, {"ramp.transition_radius", "4", "floor.length"});
  // Fits, but the release point lies on the arc (which leaves the ramp 0.402 m up): refused
  // where the release pose is made.
  try {
    coupling::initial_container_pose(parse_scenario(ramp("1.5", 1.0) + container, "bad.toml"));
    FAIL("a release on the arc was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("container.start_distance") && Contains("0.35") && Contains("transition arc"));
  }
  CHECK_NOTHROW(coupling::initial_container_pose(parse_scenario(ramp("0.5") + container, "ok.toml")));
}
