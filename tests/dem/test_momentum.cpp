// Particle-particle contacts conserve linear and angular momentum (forces equal and opposite,
// torques from one shared contact point), to round-off.
#include <catch2/catch.hpp>

#include "dem/world.hpp"
#include "scenario/random.hpp"

using namespace drumroll;
using namespace drumroll::dem;

TEST_CASE("collisions conserve linear and angular momentum", "[dem]") {
  Random rng(11);
  Particles p;
  for (int i = 0; i < 400; ++i) {
    SphereSpec s;
    s.radius = rng.uniform(0.4e-3, 0.8e-3), s.density = 1600;
    s.position = Vec3((i % 8) * 1.7e-3, ((i / 8) % 8) * 1.7e-3, (i / 64) * 1.7e-3);
    s.velocity = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.3;
    s.angular_velocity = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 100;
    p.add_sphere(s);
  }
  ContactLaw law;
  WorldSettings ws;
  ws.gravity = Vec3::Zero();
  ws.dt = 2e-6;
  World w(std::move(p), {}, law, law, ws);
  auto momenta = [&](Vec3& P, Vec3& L) {
    P = L = Vec3::Zero();
    const auto& s = w.particles().state;
    const auto& pr = w.particles().props;
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      P += pr.mass[i] * s.v[i];
      L += pr.mass[i] * s.x[i].cross(s.v[i]) + pr.inertia[i].x() * s.omega[i];
    }
  };
  Vec3 P0, L0, P1, L1;
  w.initialize();
  momenta(P0, L0);
  std::size_t contacts = 0;
  for (int k = 0; k < 5000; ++k) {
    w.step();
    contacts += w.pair_contacts();
  }
  momenta(P1, L1);
  REQUIRE(contacts > 10000);  // plenty of collisions happened
  const double pscale = 400 * 3e-6 * 0.3, lscale = pscale * 0.015;
  CHECK((P1 - P0).norm() / pscale < 1e-12);
  CHECK((L1 - L0).norm() / lscale < 1e-11);
}
