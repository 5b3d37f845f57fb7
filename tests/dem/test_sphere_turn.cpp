// A free sphere's orientation: the integrator turns spheres by the first-order update
// q += h (0, omega) q, renormalised (integrator.cpp), so a constant spin about z advances the
// angle by exactly 2 atan(h omega) a step (h = dt / 2), and q stays a unit quaternion, whether
// the renormalisation takes its series (slow spins) or the exact form (fast ones), and whether
// the sphere's block of four goes the all-sphere way or the mixed one. With the turn switched off
// (output.sphere_orientation = false) the orientations stay as they start and nothing else moves
// by a bit.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

TEST_CASE("free spheres turn by 2 atan(h omega) a step and stay unit quaternions", "[dem]") {
  // Nine spheres: two whole blocks of four (the second with one fast spin) and one partial
  // block. h omega = 1e-3 gives |q1|^2 - 1 = 1e-6, inside the series; 0.1 gives 1e-2, where the
  // series would leave |q| off by ~3e-7.
  const double dt = 2e-6, h = 0.5 * dt;
  const double slow = 1e3, fast = 1e5;  // [rad/s]
  const std::vector<double> spin = {slow, 2 * slow, 3 * slow, slow, slow, fast, 2 * slow, slow, fast};
  Particles p;
  for (std::size_t i = 0; i < spin.size(); ++i) {
    SphereSpec s;
    s.radius = 0.5e-3, s.density = 1600;
    s.position = Vec3(1e-2 * static_cast<double>(i), 0, 0);  // far apart: no contacts
    s.angular_velocity = Vec3(0, 0, spin[i]);
    p.add_sphere(s);
  }
  ContactLaw law;
  WorldSettings ws;
  ws.gravity = Vec3::Zero();
  ws.dt = dt;
  World w(std::move(p), {}, law, law, ws);
  w.initialize();
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) w.step();
  const auto& s = w.particles().state;
  const auto& pr = w.particles().props;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    const double omega = spin[pr.id[i]];
    const double angle = 2.0 * steps * std::atan(h * omega);
    const Quat expected(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
    INFO("sphere " << pr.id[i] << ", omega " << omega << " rad/s");
    CHECK(std::abs(s.q[i].norm() - 1.0) < 1e-13);
    CHECK(std::abs(std::abs(s.q[i].dot(expected)) - 1.0) < 1e-12);
    CHECK((s.q[i].vec() - expected.vec()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("spheres not turned keep their orientation and the very same dynamics", "[dem]") {
  // Eleven spheres overlapping in a row with spins and velocities, under gravity: two whole
  // blocks of four (the all-sphere path) and a partial block of three (the mixed path), their
  // contacts exchanging torques through the tangential springs.
  std::vector<Quat> start;  // as the set holds them, by id
  auto make = [&start](bool turn) {
    Particles p;
    for (int i = 0; i < 11; ++i) {
      SphereSpec s;
      s.radius = 0.5e-3, s.density = 1600;
      s.position = Vec3(0.95e-3 * i, 1e-5 * (i % 3), 0);
      s.velocity = Vec3(0.01 * (i % 2 ? 1 : -1), 0.02 * (i % 3), 0);
      s.angular_velocity = Vec3(5.0 * i, -3.0, 40.0 * (i % 4));
      s.orientation = Quat(Eigen::AngleAxisd(0.1 * i, Vec3(1, 2, 3).normalized()));
      p.add_sphere(s);
    }
    start = p.state.q;
    ContactLaw law;
    law.k_n = 600, law.friction = 0.7;
    WorldSettings ws;
    ws.dt = 2e-6;
    ws.sphere_orientation = turn;
    World w(std::move(p), {}, law, law, ws);
    w.initialize();
    for (int k = 0; k < 3000; ++k) w.step();
    return w.particles();
  };
  const Particles on = make(true), off = make(false);
  REQUIRE(on.size() == off.size());
  int turned = 0;
  for (std::size_t i = 0; i < on.size(); ++i) {
    INFO("sphere " << on.props.id[i]);
    REQUIRE(on.props.id[i] == off.props.id[i]);
    CHECK(on.state.x[i] == off.state.x[i]);
    CHECK(on.state.v[i] == off.state.v[i]);
    CHECK(on.state.omega[i] == off.state.omega[i]);
    const Quat& q0 = start[on.props.id[i]];
    CHECK(off.state.q[i].coeffs() == q0.coeffs());
    turned += on.state.q[i].coeffs() != q0.coeffs();
  }
  CHECK(turned == static_cast<int>(on.size()));  // every sphere spins: on, each has turned
}
