// Rotation of grains with a full inertia tensor: the DLM splitting conserves energy and angular
// momentum of torque-free motion and shows the intermediate-axis (tennis racket) instability.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "dem/integrator.hpp"
#include "dem/world.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {
double kinetic(const Vec3& L, const Vec3& I) { return 0.5 * L.cwiseQuotient(I).dot(L); }
}  // namespace

TEST_CASE("torque-free rotation of an asymmetric grain conserves energy and angular momentum", "[superquadric]") {
  const Vec3 I(1.0, 2.0, 3.0);
  Quat q = Quat::Identity();
  Vec3 Lb(0.3, 2.0, 0.5);  // mostly about the (unstable) intermediate axis
  const Vec3 L_world0 = q * Lb;
  const double E0 = kinetic(Lb, I);
  const double dt = 1e-3;  // |omega| dt ~ 1e-3 rad per step
  double min_axis_share = 1.0;
  for (int k = 0; k < 100000; ++k) {
    free_rotation(q, Lb, I, dt);
    min_axis_share = std::min(min_axis_share, std::abs(Lb.y()) / Lb.norm());
  }
  const Vec3 L_world = q * Lb;
  CHECK(std::abs(kinetic(Lb, I) - E0) / E0 < 1e-3);
  CHECK((L_world - L_world0).norm() / L_world0.norm() < 1e-3);
  // Intermediate axis: the spin flips over, so the share about the y axis falls far below its start.
  CHECK(min_axis_share < 0.5);
}

TEST_CASE("rotation about the largest or smallest axis is stable", "[superquadric]") {
  const Vec3 I(1.0, 2.0, 3.0);
  for (int axis : {0, 2}) {
    Quat q = Quat::Identity();
    Vec3 Lb = Vec3::Constant(0.05);
    Lb[axis] = 2.0;
    double min_share = 1.0;
    for (int k = 0; k < 100000; ++k) {
      free_rotation(q, Lb, I, 1e-3);
      min_share = std::min(min_share, std::abs(Lb[axis]) / Lb.norm());
    }
    CHECK(min_share > 0.99);
  }
}

TEST_CASE("the world's integrator conserves free super-quadrics' energy and angular momentum", "[superquadric]") {
  // One grain alone, and eight in a row (two blocks of four, which the integrator turns side by
  // side in lanes), far apart, each with its own spin.
  for (const int count : {1, 8}) {
    Particles p;
    for (int g = 0; g < count; ++g) {
      SuperquadricSpec s;
      s.half_axes = Vec3(1e-3, 0.8e-3, 0.6e-3), s.blockiness = 3.5, s.density = 1600;
      s.position = Vec3(0.01 * g, 0, 0);
      s.angular_velocity = Vec3(5 + 3 * g, 200 - 20 * g, 10 + 7 * g);
      p.add_superquadric(s);
    }
    ContactLaw law;
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = 5e-6;
    World w(std::move(p), {}, law, law, ws);
    w.initialize();
    auto state = [&](int g, double& E, Vec3& L) {
      const auto& q = w.particles().state.q[g];
      const Vec3 wb = q.conjugate() * w.particles().state.omega[g];
      const Vec3& I = w.particles().props.inertia[g];
      E = 0.5 * wb.dot(I.cwiseProduct(wb));
      L = q * I.cwiseProduct(wb);
    };
    std::vector<double> E0(count);
    std::vector<Vec3> L0(count);
    for (int g = 0; g < count; ++g) state(g, E0[g], L0[g]);
    for (int k = 0; k < 100000; ++k) w.step();
    for (int g = 0; g < count; ++g) {
      INFO("grain " << g << " of " << count);
      double E1;
      Vec3 L1;
      state(g, E1, L1);
      CHECK(std::abs(E1 - E0[g]) / E0[g] < 1e-3);
      CHECK((L1 - L0[g]).norm() / L0[g].norm() < 1e-3);
    }
  }
}
