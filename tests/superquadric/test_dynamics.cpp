// Super-quadric grains in the world: the sphere limit reproduces the sphere results, an
// off-centre impact spins a grain, a block dropped on a plane comes to rest on a face, and the
// energy ledger of a settling bed of super-quadrics closes.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/world.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {
ContactLaw law() {
  ContactLaw l;
  l.k_n = 600, l.k_t = 600 * 2.0 / 7.0, l.restitution = 0.75, l.friction = 0.5;
  return l;
}
}  // namespace

TEST_CASE("super-quadrics with n = 2 and a = b = c reproduce the sphere results", "[superquadric]") {
  // The same scene twice: spheres, then super-quadric "spheres" through the general solver.
  auto run = [](bool as_superquadric) {
    Particles p;
    const Vec3 x[3] = {Vec3(0, 0.8e-3, 0), Vec3(1.1e-3, 2.2e-3, 0.2e-3), Vec3(-0.5e-3, 3.5e-3, -0.3e-3)};
    const Vec3 v[3] = {Vec3(0.1, -0.2, 0), Vec3(-0.2, -0.3, 0.05), Vec3(0.05, -0.4, 0.1)};
    for (int i = 0; i < 3; ++i) {
      if (as_superquadric) {
        SuperquadricSpec s;
        s.half_axes = Vec3::Constant(0.6e-3), s.blockiness = 2.0, s.density = 1600, s.position = x[i], s.velocity = v[i];
        p.add_superquadric(s);
      } else {
        SphereSpec s;
        s.radius = 0.6e-3, s.density = 1600, s.position = x[i], s.velocity = v[i];
        p.add_sphere(s);
      }
    }
    WorldSettings ws;
    ws.dt = 2e-6;
    World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law(), law(), ws);
    w.initialize();
    for (int k = 0; k < 15000; ++k) w.step();
    std::vector<Vec3> out(3);
    for (std::size_t i = 0; i < 3; ++i) out[w.particles().props.id[i]] = w.particles().state.v[i];
    return std::pair{out, w.energy().dissipated_total()};
  };
  const auto [vs, ds] = run(false);
  const auto [vq, dq] = run(true);
  CHECK(ds > 0);
  for (int i = 0; i < 3; ++i) CHECK((vq[i] - vs[i]).norm() <= 1e-6 * vs[i].norm());
  CHECK(dq == Approx(ds).epsilon(1e-6));
}

TEST_CASE("an off-centre impact spins a super-quadric", "[superquadric]") {
  // An elongated grain falls flat, tilted, onto a plane: the first contact is off its centre,
  // so the impact starts a spin although it fell without one.
  Particles p;
  SuperquadricSpec s;
  s.half_axes = Vec3(1.5e-3, 0.5e-3, 0.5e-3), s.blockiness = 4.0, s.density = 1600;
  s.position = Vec3(0, 1.2e-3, 0), s.velocity = Vec3(0, -0.3, 0);
  s.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  p.add_superquadric(s);
  WorldSettings ws;
  ws.dt = 2e-6;
  ws.gravity = Vec3::Zero();
  World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law(), law(), ws);
  w.initialize();
  for (int k = 0; k < 3000; ++k) w.step();
  CHECK(std::abs(w.particles().state.omega[0].z()) > 50.0);  // rad/s
  CHECK(w.contact_failures() == 0);
}

TEST_CASE("a block dropped on a plane comes to rest on a face", "[superquadric]") {
  Particles p;
  SuperquadricSpec s;
  s.half_axes = Vec3(1.0e-3, 0.7e-3, 0.5e-3), s.blockiness = 5.0, s.density = 1600;
  s.position = Vec3(0, 3e-3, 0);
  s.orientation = Quat(Eigen::AngleAxisd(0.5, Vec3(1, 1, 0.3).normalized()));  // lands on an edge
  p.add_superquadric(s);
  WorldSettings ws;
  ws.dt = 4e-6;
  World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law(), law(), ws);
  w.initialize();
  for (int k = 0; k < 150000; ++k) w.step();  // 0.6 s
  const Mat3 R = w.particles().state.q[0].toRotationMatrix();
  // On a face: one body axis is vertical.
  double best = 0;
  for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(R.col(k).y()));
  CHECK(best > 0.999);
  CHECK(w.particles().state.v[0].norm() < 1e-3);
  // Resting height: the half axis along the vertical body axis, less the static overlap.
  int up = 0;
  for (int k = 1; k < 3; ++k) if (std::abs(R.col(k).y()) > std::abs(R.col(up).y())) up = k;
  CHECK(w.particles().state.x[0].y() == Approx(s.half_axes[up]).epsilon(0.01));
}

TEST_CASE("the energy ledger closes for a settling bed of super-quadrics", "[superquadric]") {
  Scene scene = test::scene_from(R"(
[simulation]
dt_fraction = 0.05
[contact]
k_n = 600.0
restitution = 0.75
friction = 0.7
[particles]
shape = "superquadric"
count = 250
major_axis_min = 0.8e-3
major_axis_max = 1.6e-3
seed = 2
region_min = [-0.005, 0.0, -0.005]
region_max = [0.005, 0.05, 0.005]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.03, 0]
axis = [0, 1, 0]
radius = 0.0055
length = 0.08
capped = false
)");
  dem::World& w = *scene.world;
  double worst = 0;
  for (int k = 0; k < 25; ++k) {
    test::run_for(w, 0.01);
    worst = std::max(worst, std::abs(w.balance_error()));
  }
  const dem::EnergyTotals e = w.energy();
  CHECK(e.dissipated_total() > 0.5 * w.initial_energy());
  CHECK(worst < 0.01);
  CHECK(w.contact_failures() == 0);
}

TEST_CASE("a super-quadric bounces off a mesh floor as off the analytic plane", "[superquadric]") {
  // Two triangles tile the floor; the grain lands on their shared diagonal.
  std::vector<std::array<Vec3, 3>> soup = {{Vec3(-0.01, 0, -0.01), Vec3(-0.01, 0, 0.01), Vec3(0.01, 0, 0.01)},
                                           {Vec3(-0.01, 0, -0.01), Vec3(0.01, 0, 0.01), Vec3(0.01, 0, -0.01)}};
  auto mesh = std::make_shared<TriangleMesh>(TriangleMesh::from_triangles(soup, 1e-12));
  auto drop = [&](const Wall& floor) {
    Particles p;
    SuperquadricSpec s;
    s.half_axes = Vec3(0.7e-3, 0.5e-3, 0.4e-3), s.blockiness = 3.5, s.density = 1600;
    s.position = Vec3(0.0002, 1.0e-3, 0.0002), s.velocity = Vec3(0.02, -0.2, 0);
    s.orientation = Quat(Eigen::AngleAxisd(0.4, Vec3(1, 0.5, 0.2).normalized()));
    p.add_superquadric(s);
    WorldSettings ws;
    ws.dt = 2e-6;
    World w(std::move(p), {floor}, law(), law(), ws);
    w.initialize();
    for (int k = 0; k < 2000; ++k) w.step();  // 4 ms: the grain has hit the floor and rebounded
    return std::pair{w.particles().state.v[0], w.particles().state.omega[0]};
  };
  const auto [va, wa] = drop(make_plane_wall(Vec3::Zero(), Vec3::UnitY()));
  const auto [vb, wb] = drop(make_mesh_wall(mesh));
  CHECK(va.y() > 0.0);  // it bounced
  CHECK((vb - va).norm() < 1e-6 * va.norm());
  CHECK((wb - wa).norm() < 1e-6 * wa.norm());
}
