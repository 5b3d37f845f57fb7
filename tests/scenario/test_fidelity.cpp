// Fidelity levels: each level sets the knobs that apply to the scene to its documented values,
// yields to the keys a user gives, and an unknown level is refused naming file, key and value.
#include <catch2/catch.hpp>
#include <map>
#include <sstream>
#include <string>

#include "run/scene.hpp"
#include "scenario/fidelity.hpp"
#include "support/fixtures.hpp"
#include "scenario/input_error.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

namespace {

// A free-rolling container on a ramp with a generated super-quadric bed.
const std::string kScene = test::kRampScene + R"(
[particles]
shape = "superquadric"
count = 800
)";

std::map<std::string, std::string> as_map(const std::vector<std::pair<std::string, std::string>>& kv) {
  return {kv.begin(), kv.end()};
}

Scenario with_level(const std::string& toml, const std::string& level, std::vector<Override> sets = {}) {
  sets.insert(sets.begin(), {"simulation.fidelity", "\"" + level + "\""});
  return parse_scenario(toml, "f.toml", sets);
}

}  // namespace

TEST_CASE("each level sets the step, grain model, coarse-graining, carry and sub-steps it documents", "[scenario]") {
  struct Expect {
    const char* level;
    bool spheres;
    double coarse, dt_fraction;
    std::int64_t carry;
    int substeps;
  };
  for (const Expect& e : {Expect{"draft", true, 2.0, 0.2, 0, 5}, Expect{"design", false, 1.0, 0.3, 8, 5},
                          Expect{"publication", false, 1.0, 0.15, 0, 1}}) {
    INFO(e.level);
    const Scenario s = with_level(kScene, e.level);
    CHECK(s.fidelity.level == e.level);
    CHECK(s.fidelity.kept.empty());
    CHECK(s.population.spheres_of_equal_volume == e.spheres);
    CHECK(s.population.coarse_grain == e.coarse);
    // draft's spheres take the spheres' step; the super-quadric levels take theirs
    CHECK(s.simulation.dt_fraction == e.dt_fraction);
    CHECK(s.simulation.contact_carry_steps == e.carry);
    CHECK(s.motion.substeps == e.substeps);
    CHECK(as_map(s.fidelity.applied).count("simulation.dt_fraction") == 1);
    CHECK(as_map(s.fidelity.applied).count("simulation.contact_carry_steps") == (e.spheres ? 0 : 1));  // spheres have no carry
  }
  // Spheres from the start take the spheres' steps, and have no carry to set.
  const Scenario spheres = with_level(kScene + "radius = 1e-3\n", "publication", {{"particles.shape", "\"sphere\""}});
  CHECK(spheres.simulation.dt_fraction == 0.05);
  CHECK(as_map(spheres.fidelity.applied).count("simulation.contact_carry_steps") == 0);
  CHECK(with_level(kScene + "radius = 1e-3\n", "design", {{"particles.shape", "\"sphere\""}}).simulation.dt_fraction == 0.1);
}

TEST_CASE("a key given with --set beats any level; a file's key beats the file's level, not the command line's", "[scenario]") {
  const std::string file_level = kScene + "[simulation]\nfidelity = \"draft\"\ndt_fraction = 0.07\n";
  // The file's own level yields to the file's key.
  const Scenario in_file = parse_scenario(file_level, "f.toml");
  CHECK(in_file.simulation.dt_fraction == 0.07);
  CHECK(as_map(in_file.fidelity.kept).at("simulation.dt_fraction") == "0.07");
  // A level from the command line replaces it.
  const Scenario from_cli = with_level(file_level, "publication");
  CHECK(from_cli.simulation.dt_fraction == 0.15);
  CHECK(as_map(from_cli.fidelity.applied).at("simulation.dt_fraction") == "0.15");
  // --set beats both.
  const Scenario set = with_level(file_level, "publication", {{"simulation.dt_fraction", "0.11"}});
  CHECK(set.simulation.dt_fraction == 0.11);
  CHECK(as_map(set.fidelity.kept).at("simulation.dt_fraction") == "0.11");
  // An explicit step is never replaced by a fraction.
  const Scenario dt = with_level(kScene, "draft", {{"simulation.dt", "1e-6"}});
  CHECK(*dt.simulation.dt == 1e-6);
  CHECK(as_map(dt.fidelity.applied).count("simulation.dt_fraction") == 0);
}

TEST_CASE("a level leaves alone what does not apply: a settled bed's grains, a prescribed container's sub-steps", "[scenario]") {
  const Scenario bed = with_level(kScene + "from = \"bed.h5\"\n", "draft", {{"particles.count", "1"}});
  const auto applied = as_map(bed.fidelity.applied);
  CHECK(applied.count("particles.coarse_grain") == 0);
  CHECK(applied.count("particles.spheres_of_equal_volume") == 0);
  CHECK(applied.at("simulation.dt_fraction") == "0.3");  // the bed's [particles] shape: super-quadrics
  const Scenario prescribed = with_level(kScene + "[motion]\nmode = \"prescribed\"\nkinematics = \"" DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_kinematics.csv\"\n", "draft");
  CHECK(as_map(prescribed.fidelity.applied).count("motion.substeps") == 0);
}

TEST_CASE("an unknown level is refused naming the file, the key and the value", "[scenario]") {
  for (const char* bad : {"\"fast\"", "3", "\"\""}) {
    INFO(bad);
    try {
      parse_scenario(kScene, "f.toml", {{"simulation.fidelity", bad}});
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Contains("f.toml") && Contains("simulation.fidelity") && Contains("draft"));
    }
  }
  CHECK_THROWS_AS(parse_scenario(kScene + "from = \"bed.h5\"\ncoarse_grain = 2\n", "f.toml"), InputError);
  CHECK_THROWS_AS(parse_scenario(kScene + "coarse_grain = 0.5\n", "f.toml"), InputError);
}

TEST_CASE("coarse-graining by f makes grains f times larger and f^3 fewer at the same fill mass", "[scenario]") {
  // A count: exactly count / f^3 grains of f times the radius.
  const std::string count = "[particles]\ncount = 1000\nradius = 0.5e-3\nsettle_time = 0\n"
                            "[[wall]]\ntype = \"cylinder\"\naxis = [0, 0, 1]\nradius = 0.0375\nlength = 0.2\n";
  const Scenario s = parse_scenario(count, "cg.toml", {{"particles.coarse_grain", "2"}});
  CHECK(*s.population.count == 125);
  CHECK(s.population.radius_min == Approx(1e-3).epsilon(1e-12));
  // A fill fraction: the generated beds' masses agree to within one coarse grain's mass.
  const std::string fill = "[particles]\nfill = 0.2\nradius_min = 0.5e-3\nradius_max = 0.7e-3\nsettle_time = 0\n"
                           "[[wall]]\ntype = \"cylinder\"\naxis = [0, 0, 1]\nradius = 0.0375\nlength = 0.05\n";
  auto bed_mass = [&](const char* f, std::size_t& n) {
    std::ostringstream log;
    const Scene scene = assemble_scene(parse_scenario(fill, "cg.toml", {{"particles.coarse_grain", f}}), std::nullopt, log);
    double m = 0;
    for (double mi : scene.world->particles().props.mass) m += mi;
    n = scene.world->particles().size();
    return m;
  };
  std::size_t fine = 0, coarse = 0;
  const double m1 = bed_mass("1", fine), m3 = bed_mass("3", coarse);
  const double grain = 1600 * 4.0 / 3.0 * kPi * std::pow(3 * 0.7e-3, 3);
  INFO(fine << " fine grains, " << m1 << " kg; " << coarse << " coarse, " << m3 << " kg");
  CHECK(static_cast<double>(coarse) == Approx(fine / 27.0).epsilon(0.15));
  CHECK(std::abs(m3 - m1) < grain);
}
