// A key that is accepted but has no effect in its scenario is named, with its value and why,
// instead of being dropped in silence.
#include <catch2/catch.hpp>
#include <string>

#include "scenario/scenario.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

namespace {

const std::string& kRamp = test::kRampScene;

std::string all_warnings(const std::string& toml) {
  const Scenario s = parse_scenario(toml, "w.toml");
  std::string all;
  for (const std::string& w : s.warnings) all += w + "\n";
  return all;
}

}  // namespace

TEST_CASE("a scenario whose keys all take effect has no warnings", "[scenario]") {
  CHECK(all_warnings(kRamp + "[particles]\ncount = 10\nradius = 1e-3\n") == "");
  CHECK(all_warnings(kRamp + "[particles]\nfrom = \"bed.h5\"\n") == "");
  CHECK(all_warnings(kRamp + "[motion]\nsubsteps = 4\n") == "");
}

TEST_CASE("the generator's keys beside a settled bed are named as ignored", "[scenario]") {
  const std::string w = all_warnings(kRamp + "[particles]\nfrom = \"bed.h5\"\ncount = 500\nseed = 7\nsettle_time = 0.2\n");
  CHECK_THAT(w, Contains("w.toml") && Contains("particles.count = 500") && Contains("particles.seed = 7") &&
                    Contains("particles.settle_time = 0.2") && Contains("settled bed particles.from"));
  CHECK_THAT(all_warnings(kRamp + "[particles]\ncount = 5\nradius = 1e-3\nsettle_time = 0\nsave_settled = \"x.h5\"\n"),
             Contains("particles.save_settled") && Contains("not settled"));
}

TEST_CASE("a container density beside its mass is named as ignored", "[scenario]") {
  CHECK_THAT(all_warnings(kRamp + "density = 1200\n"), Contains("container.density = 1200") && Contains("container.mass is given"));
  // Without a mass the density makes the mass, with the wall thickness: no warning.
  const std::string from_density = R"(
[ramp]
angle_deg = 20
[container]
wall_thickness = 2e-3
density = 1200
start_distance = 0.3
)";
  CHECK(all_warnings(from_density) == "");
}

TEST_CASE("prescribed motion names the free-rolling keys it ignores, free motion the trace", "[scenario]") {
  const std::string trace = DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_kinematics.csv";
  const std::string prescribed = kRamp + "rolling_resistance = 1e-3\n[motion]\nmode = \"prescribed\"\nkinematics = \"" + trace +
                                 "\"\nsubsteps = 3\n";
  const std::string w = all_warnings(prescribed);
  CHECK_THAT(w, Contains("motion.substeps = 3") && Contains("container.rolling_resistance = 0.001") &&
                    Contains("kinematics trace"));
  CHECK_THAT(w, !Contains("ramp.friction"));  // not given, so not named
  CHECK_THAT(all_warnings(kRamp + "[motion]\nkinematics = \"" + trace + "\"\n"), Contains("motion.kinematics") && Contains("free"));
}

TEST_CASE("stop criteria and a reference without a container are named as ignored", "[scenario]") {
  const std::string w = all_warnings("[[particle]]\nradius = 1e-3\ndensity = 1000\nposition = [0, 0, 0]\n[stop]\nspeed = 0.01\n");
  CHECK_THAT(w, Contains("[stop]") && Contains("no [container]"));
}
