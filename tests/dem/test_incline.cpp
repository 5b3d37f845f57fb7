// A sphere on an incline: below atan(3.5 mu) it rolls without slip at 5/7 g sin(theta); above,
// it rolls and slips at the Coulomb acceleration g (sin(theta) - mu cos(theta)).
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

struct Motion {
  double acceleration;  // along the slope [m/s^2]
  double slip;          // |v - omega R| / v at the end
};

Motion roll(double theta_deg, double mu) {
  const double r = 0.6e-3, rho = 1600, g = 9.81;
  const double th = theta_deg * kPi / 180;
  ContactLaw law;
  law.k_n = 600, law.k_t = 600 * 2.0 / 7.0, law.restitution = 0.75, law.friction = mu;
  Particles p;
  SphereSpec s;
  s.radius = r, s.density = rho;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  s.position = Vec3(0, r - m * g * std::cos(th) / law.k_n, 0);  // resting at its static overlap
  p.add_sphere(s);
  WorldSettings ws;
  ws.gravity = Vec3(g * std::sin(th), -g * std::cos(th), 0);  // the slope is the x axis
  ws.dt = 2e-6;
  World w(std::move(p), {make_plane_wall(Vec3::Zero(), Vec3::UnitY())}, law, law, ws);
  w.initialize();
  // Let the contact's tangential spring load, then fit v(t) over 20 ms.
  for (int k = 0; k < 2500; ++k) w.step();
  const double t0 = w.time(), v0 = w.particles().state.v[0].x();
  for (int k = 0; k < 10000; ++k) w.step();
  const double v1 = w.particles().state.v[0].x();
  const double spin = -w.particles().state.omega[0].z() * r;
  return {(v1 - v0) / (w.time() - t0), std::abs(v1 - spin) / v1};
}

}  // namespace

TEST_CASE("a sphere rolls without slip below the critical incline", "[dem]") {
  const double mu = 0.3;  // atan(3.5 mu) = 46.4 deg
  for (double deg : {10.0, 30.0}) {
    const Motion m = roll(deg, mu);
    INFO(deg << " deg");
    CHECK(m.acceleration == Approx(5.0 / 7.0 * 9.81 * std::sin(deg * kPi / 180)).epsilon(0.01));
    CHECK(m.slip < 0.01);
  }
}

TEST_CASE("a sphere slips at the Coulomb acceleration above the critical incline", "[dem]") {
  const double mu = 0.1;  // atan(3.5 mu) = 19.3 deg
  for (double deg : {30.0, 45.0}) {
    const double th = deg * kPi / 180;
    const Motion m = roll(deg, mu);
    INFO(deg << " deg");
    CHECK(m.acceleration == Approx(9.81 * (std::sin(th) - mu * std::cos(th))).epsilon(0.01));
    CHECK(m.slip > 0.05);
  }
}
