// One and two threads give bitwise identical trajectories: every force is summed per particle
// in a fixed order and every total over fixed chunks.
#include <catch2/catch.hpp>
#include <omp.h>

#include <string>

#include "support/fixtures.hpp"

using namespace drumroll;

namespace {

// Spheres falling into a turning open cylinder on a floor, `count` of them.
std::string sphere_scene(int count) {
  return R"(
[simulation]
dt_fraction = 0.1
[particles]
count = )" + std::to_string(count) + R"(
radius_min = 0.5e-3
radius_max = 0.7e-3
region_min = [-0.006, 0.0, -0.006]
region_max = [0.006, 0.04, 0.006]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.02, 0]
axis = [0, 1, 0]
radius = 0.0075
length = 0.06
capped = false
angular_velocity = [0, 30, 0]
)";
}

// The same for `count` super-quadrics, at ten g: the bed forms within a test's time.
std::string superquadric_scene(int count) {
  return R"(
[simulation]
dt_fraction = 0.15
gravity = [0, -100, 0]
[particles]
shape = "superquadric"
count = )" + std::to_string(count) + R"(
major_axis_min = 0.8e-3
major_axis_max = 1.6e-3
seed = 3
region_min = [-0.005, 0.0, -0.005]
region_max = [0.005, 0.04, 0.005]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.03, 0]
axis = [0, 1, 0]
radius = 0.0075
length = 0.08
capped = false
angular_velocity = [0, 30, 0]
)";
}

// The scene of `toml` run for `duration` on `threads` threads.
Scene trajectory(const std::string& toml, int threads, double duration) {
  omp_set_num_threads(threads);
  Scene scene = test::scene_from(toml);
  test::run_for(*scene.world, duration);
  omp_set_num_threads(2);
  return scene;
}

// How many grains have the same position, velocity, spin, orientation and id in both, in every bit.
std::size_t grains_alike(const Scene& a, const Scene& b) {
  const auto& pa = a.world->particles();
  const auto& pb = b.world->particles();
  REQUIRE(pa.size() == pb.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    same += pa.state.x[i] == pb.state.x[i] && pa.state.v[i] == pb.state.v[i] &&
            pa.state.omega[i] == pb.state.omega[i] && pa.state.q[i].coeffs() == pb.state.q[i].coeffs() &&
            pa.props.id[i] == pb.props.id[i];
  return same;
}

}  // namespace

TEST_CASE("results for 1 and 2 threads are bitwise identical", "[dem]") {
  const std::string toml = sphere_scene(1500);
  Scene a = trajectory(toml, 1, 0.05), b = trajectory(toml, 2, 0.05);
  CHECK(grains_alike(a, b) == a.world->particles().size());
  CHECK(a.world->walls()[1].force == b.world->walls()[1].force);
  CHECK(a.world->walls()[1].torque == b.world->walls()[1].torque);
  CHECK(a.world->energy().dissipated_total() == b.world->energy().dissipated_total());
}

TEST_CASE("super-quadrics: 1, 2 and 3 threads give bitwise identical trajectories", "[dem]") {
  // The pair pass hands runs of slabs to threads by their last cost and lets a thread that is
  // done take others' runs: which thread evaluates a run must not matter.
  const std::string toml = superquadric_scene(300);
  Scene a = trajectory(toml, 1, 0.03);
  for (int threads : {2, 3}) {
    Scene b = trajectory(toml, threads, 0.03);
    CHECK(grains_alike(a, b) == a.world->particles().size());
    CHECK(a.world->energy().dissipated_total() == b.world->energy().dissipated_total());
    CHECK(a.world->pair_contacts() == b.world->pair_contacts());
  }
  CHECK(a.world->pair_contacts() > 50);  // the bed touches: the pair pass did work
}

TEST_CASE("steps taken many at a time end in the state of single steps, to the bit", "[dem]") {
  // World::steps merges each step's closing half kick with the next step's opening kick and
  // drift; the grains must not see the difference. Spheres (blocks of four and a last, short
  // block) and super-quadrics (blocks with full inertia tensors), with a turning wall.
  for (const auto& [toml, duration] : {std::pair{sphere_scene(1499), 0.05}, std::pair{superquadric_scene(301), 0.03}}) {
    Scene one = test::scene_from(toml), many = test::scene_from(toml);
    const auto total = static_cast<std::int64_t>(duration / one.world->dt());
    for (std::int64_t k = 0; k < total; ++k) one.world->step();
    for (std::int64_t done = 0; done < total; done += 37) many.world->steps(std::min<std::int64_t>(37, total - done));
    REQUIRE(many.world->steps() == total);
    CHECK(grains_alike(one, many) == one.world->particles().size());
    CHECK(one.world->particles().state.f == many.world->particles().state.f);
    CHECK(one.world->particles().state.torque == many.world->particles().state.torque);
    CHECK(one.world->walls()[0].force == many.world->walls()[0].force);
    CHECK(one.world->energy().dissipated_total() == many.world->energy().dissipated_total());
    CHECK(one.world->energy().dissipated_total() > 0);  // the grains met: the steps did work
  }
}
