// Walls: meshes behave like the analytic surface they tessellate (no double counting on shared
// edges and vertices, springs carried across triangles), moving walls drag grains with their
// surface velocity, and each wall reports the loads its contacts put on it, summed over the
// contact pass's ranges.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dem/world.hpp"
#include "scenario/random.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

ContactLaw law() {
  ContactLaw l;
  l.k_n = 600, l.k_t = 600 * 2.0 / 7.0, l.restitution = 0.75, l.friction = 0.5;
  return l;
}

// A square floor y = 0 of side 2h split into (2n)^2 cells of two triangles each.
std::shared_ptr<TriangleMesh> floor_mesh(double h, int n) {
  std::vector<std::array<Vec3, 3>> soup;
  const double c = h / n;
  for (int i = -n; i < n; ++i)
    for (int k = -n; k < n; ++k) {
      const Vec3 a(i * c, 0, k * c), b((i + 1) * c, 0, k * c), d(i * c, 0, (k + 1) * c), e((i + 1) * c, 0, (k + 1) * c);
      soup.push_back({a, d, e});
      soup.push_back({a, e, b});
    }
  return std::make_shared<TriangleMesh>(TriangleMesh::from_triangles(soup, 1e-12));
}

struct Final {
  Vec3 x, v, omega;
};

Final drop(const Wall& floor, const Vec3& start, const Vec3& velocity, double seconds) {
  Particles p;
  SphereSpec s;
  s.radius = 0.6e-3, s.density = 1600, s.position = start, s.velocity = velocity;
  p.add_sphere(s);
  WorldSettings ws;
  ws.dt = 1e-6;
  World w(std::move(p), {floor}, law(), law(), ws);
  w.initialize();
  const auto n = static_cast<int>(seconds / ws.dt);
  for (int k = 0; k < n; ++k) w.step();
  return {w.particles().state.x[0], w.particles().state.v[0], w.particles().state.omega[0]};
}

}  // namespace

TEST_CASE("a mesh floor gives the analytic plane's bounce on faces, shared edges and vertices", "[dem]") {
  const Wall plane = make_plane_wall(Vec3::Zero(), Vec3::UnitY());
  const Wall mesh = make_mesh_wall(floor_mesh(0.01, 4));
  // On a face, on an edge shared by two triangles (the diagonal), on a vertex shared by six.
  for (const Vec3& at : {Vec3(0.0011, 0, 0.0003), Vec3(0.001, 0, 0.001), Vec3(0.0025, 0, 0.0025)}) {
    const Vec3 start = at + Vec3(0, 0.7e-3, 0);
    const Final a = drop(plane, start, Vec3(0, -0.3, 0), 0.002);
    const Final b = drop(mesh, start, Vec3(0, -0.3, 0), 0.002);
    INFO("impact at " << at.transpose());
    CHECK(b.v.y() == Approx(a.v.y()).epsilon(1e-9));
    CHECK(a.v.y() > 0.1);  // it did bounce
  }
}

TEST_CASE("a grain rolling over many triangles keeps its tangential spring", "[dem]") {
  const Wall plane = make_plane_wall(Vec3::Zero(), Vec3::UnitY());
  const Wall mesh = make_mesh_wall(floor_mesh(0.02, 16));  // 1.25 mm cells: many crossings
  const Vec3 start(-0.005, 0.6e-3 - 2.37e-8, 0.0003);  // resting at its static overlap
  const Final a = drop(plane, start, Vec3(0.2, 0, 0.05), 0.04);
  const Final b = drop(mesh, start, Vec3(0.2, 0, 0.05), 0.04);
  CHECK(b.x.x() > 0.0);  // crossed several cells
  CHECK((b.v - a.v).norm() < 1e-6 * a.v.norm() + 1e-9);
  CHECK((b.omega - a.omega).norm() < 1e-6 * a.omega.norm());
}

TEST_CASE("the inside of an analytic cylinder and its caps bounce grains back", "[dem]") {
  const ContactLaw l = law();
  for (const Vec3& v : {Vec3(0.2, 0, 0), Vec3(0, 0, 0.2)}) {
    Particles p;
    SphereSpec s;
    s.radius = 0.6e-3, s.density = 1600, s.position = Vec3(0.008, 0, 0.008), s.velocity = v;
    p.add_sphere(s);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = 1e-6;
    World w(std::move(p), {make_cylinder_wall(Vec3::Zero(), Vec3::UnitZ(), 0.01, 0.02, true)}, l, l, ws);
    w.initialize();
    for (int k = 0; k < 30000; ++k) w.step();
    const Vec3 out = w.particles().state.v[0];
    CHECK(out.dot(v) == Approx(-0.75 * v.squaredNorm()).epsilon(0.01));
  }
}

TEST_CASE("a spinning drum drags a grain resting on it with its surface velocity", "[dem]") {
  const ContactLaw l = law();
  Particles p;
  SphereSpec s;
  s.radius = 0.6e-3, s.density = 1600, s.position = Vec3(0, -0.01 + 0.6e-3 - 2e-5, 0);
  p.add_sphere(s);
  WorldSettings ws;
  ws.dt = 1e-6;
  Wall drum = make_cylinder_wall(Vec3::Zero(), Vec3::UnitZ(), 0.01, 0.02, true);
  drum.twist.angular_velocity = Vec3(0, 0, 2.0);  // surface speed 0.02 m/s at the bottom, +x
  World w(std::move(p), {drum}, l, l, ws);
  w.initialize();
  for (int k = 0; k < 20000; ++k) w.step();
  CHECK(w.particles().state.v[0].x() > 0.002);  // dragged along +x by friction
  // The drum's pose turned as its twist says, yet its surface (hence the contact) is unchanged.
  CHECK(std::abs(Eigen::AngleAxisd(w.walls()[0].pose.orientation).angle() - 2.0 * w.time()) < 1e-9);
}

TEST_CASE("walls report the force and torque their contacts put on them", "[dem]") {
  const ContactLaw l = law();
  Particles p;
  const double r = 0.6e-3, rho = 1600, g = 9.81;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  SphereSpec s;
  s.radius = r, s.density = rho, s.position = Vec3(0.003, r - m * g / l.k_n, 0.001);
  p.add_sphere(s);
  WorldSettings ws;
  ws.dt = 1e-6;
  Wall floor = make_plane_wall(Vec3::Zero(), Vec3::UnitY());
  floor.torque_reference = Vec3::Zero();
  World w(std::move(p), {floor}, l, l, ws);
  w.initialize();
  for (int k = 0; k < 20000; ++k) w.step();
  const Wall& f = w.walls()[0];
  CHECK(f.force.y() == Approx(-m * g).epsilon(1e-3));
  const Vec3 expected = Vec3(0.003, 0, 0.001).cross(Vec3(0, -m * g, 0));
  CHECK((f.torque - expected).norm() < 2e-3 * expected.norm());
}

// The contact pass evaluates the wall contacts range by range of the grain order and sums each
// range's loads on the walls in its own slot (contact_pass.cpp). Whatever a wall pushes on the
// grains must come back on the wall, over every slot: pair forces cancel, so with no gravity the
// grains' summed force is the walls' negated, and the grains' moment about the origin is the
// walls' negated (each wall's torque is about its torque_reference). Spheres and super-quadrics,
// in a capped cylinder, with a bed long enough to span many slabs.
TEST_CASE("the walls receive the opposite of every load their contacts put on the grains", "[dem]") {
  for (const bool superquadrics : {false, true}) {
    Random rng(5);
    Particles p;
    const double R = 6e-3, L = 40e-3;
    for (int i = 0; i < 3000; ++i) {
      const double angle = rng.uniform(0, 2 * kPi), rho = R * std::sqrt(rng.uniform(0, 1)) * 0.85;
      const Vec3 x(rho * std::cos(angle), rho * std::sin(angle), rng.uniform(-0.48, 0.48) * L);
      const Vec3 v = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.5;
      if (superquadrics && i % 2 == 0) {
        SuperquadricSpec s;
        s.half_axes = Vec3(0.6e-3, 0.5e-3, 0.45e-3), s.blockiness = 3, s.density = 1600;
        s.position = x, s.velocity = v;
        s.orientation = Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
        p.add_superquadric(s);
      } else {
        SphereSpec s;
        s.radius = 0.5e-3, s.density = 1600, s.position = x, s.velocity = v;
        p.add_sphere(s);
      }
    }
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = 1e-6;
    Wall tube = make_cylinder_wall(Vec3::Zero(), Vec3::UnitZ(), R, L, true);
    tube.torque_reference = Vec3(1e-3, -2e-3, 3e-3);  // not the origin: the test covers the shift
    World w(std::move(p), {tube}, law(), law(), ws);
    w.initialize();
    REQUIRE(w.neighbors().slab_start.size() > 16);  // several runs of slabs, both phases
    std::size_t touching = 0;
    double worst_force = 0, worst_moment = 0;
    for (int k = 0; k < 400; ++k) {
      w.step();
      touching += w.wall_contacts();
      const auto& s = w.particles().state;
      Vec3 force = Vec3::Zero(), moment = Vec3::Zero(), scale = Vec3::Zero();
      for (std::size_t i = 0; i < w.particles().size(); ++i) {
        force += s.f[i], moment += s.x[i].cross(s.f[i]) + s.torque[i];
        scale += s.f[i].cwiseAbs();
      }
      const Wall& wall = w.walls()[0];
      worst_force = std::max(worst_force, (force + wall.force).norm() / scale.norm());
      worst_moment = std::max(worst_moment, (moment + wall.torque + wall.torque_reference.cross(wall.force)).norm() /
                                                (scale.norm() * R));
    }
    INFO("super-quadrics: " << superquadrics);
    REQUIRE(touching > 400 * 50);  // many grains on the wall at every step
    CHECK(worst_force < 1e-12);
    CHECK(worst_moment < 1e-12);
  }
}
