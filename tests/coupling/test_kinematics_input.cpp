// Kinematics traces and container set-ups that cannot work are refused with file and line.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "coupling/kinematics_trace.hpp"
#include "coupling/small_container.hpp"
#include "scenario/input_error.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
std::string csv(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
void refused(const std::string& path, const std::vector<std::string>& fragments, double t_end = 0.04) {
  try {
    coupling::KinematicsTrace::load(path, t_end);
    FAIL("accepted " << path);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Contains(path));
    for (const auto& f : fragments) CHECK_THAT(e.what(), Contains(f));
  }
}
}  // namespace

TEST_CASE("a kinematics trace is interpolated linearly and integrated exactly", "[coupling]") {
  const std::string f = csv("trace_ok.csv", "t,vx,vy,omega\n0,0,0,0\n0.02,0.2,-0.1,-5\n0.04,0.2,-0.1,-5\n");
  const auto k = coupling::KinematicsTrace::load(f, 0.04);
  const auto a = k.at(0.01);
  CHECK(a.vx == Approx(0.1));
  CHECK(a.dx == Approx(0.5 * 0.1 * 0.01));  // area under the ramp-up
  const auto b = k.at(0.03);
  CHECK(b.dx == Approx(0.5 * 0.2 * 0.02 + 0.2 * 0.01));
  CHECK(b.dangle == Approx(-5 * (0.01 + 0.01)));
}

TEST_CASE("bad kinematics traces are refused naming the file and line", "[coupling]") {
  refused(csv("trace_cols.csv", "t,vx,omega\n0,0,0\n0.1,0,0\n"), {"missing column 'vy'"});
  refused(csv("trace_order.csv", "t,vx,vy,omega\n0,0,0,0\n0.02,0,0,0\n0.01,0,0,0\n"), {":4:", "not after"});
  refused(csv("trace_nan.csv", "t,vx,vy,omega\n0,0,0,0\n0.02,nan,0,0\n"), {":3:", "nan"});
  refused(csv("trace_short.csv", "t,vx,vy,omega\n0,0,0,0\n0.02,0,0,0\n"), {"before simulation.t_end"}, 1.0);
  refused(csv("trace_text.csv", "t,vx,vy,omega\n0,0,0,0\n0.02,fast,0,0\n"), {":3:", "'fast' is not a number"});
  refused(fs::temp_directory_path() / "no_such_trace.csv", {"cannot read"});
}

TEST_CASE("containers that cannot be released are refused", "[coupling]") {
  auto bad = [](const std::vector<Override>& o, const std::string& fragment) {
    try {
      test::coupled_from(test::small_container(10), o);
      FAIL("accepted");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK_THAT(e.what(), Contains(fragment));
    }
  };
  bad({{"container.start_distance", "0.5"}}, "does not fit on the ramp");
  bad({{"container.start_distance", "0.001"}}, "already touches the floor");
  bad({{"container.mass", "-0.1"}}, "container.mass");
  bad({{"container.outer_radius", "0.03"}}, "outer_radius");
  bad({{"simulation.gravity", "[0, 0, -9.81]"}}, "gravity along -y");
}
