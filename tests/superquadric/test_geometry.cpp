// Super-quadric mass properties against the sphere and cube limits and a Monte Carlo estimate;
// bounding volumes contain the grain.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_geometry.hpp"
#include "scenario/random.hpp"

using namespace drumroll;
using namespace drumroll::dem;

TEST_CASE("super-quadric mass properties reduce to the sphere and approach the cube", "[superquadric]") {
  const double r = 1e-3, rho = 1600;
  const SuperquadricMass s = superquadric_mass(Vec3::Constant(r), 2.0, rho);
  CHECK(s.volume == Approx(4.0 / 3.0 * kPi * r * r * r).epsilon(1e-12));
  CHECK(s.inertia.x() == Approx(0.4 * s.mass * r * r).epsilon(1e-12));
  const Vec3 h(1e-3, 0.8e-3, 0.6e-3);
  const SuperquadricMass c = superquadric_mass(h, 200.0, rho);  // blockiness 200: a cube to 1 %
  const double V = 8 * h.prod(), m = rho * V;
  CHECK(c.volume == Approx(V).epsilon(0.01));
  CHECK(c.inertia.x() == Approx(m / 3 * (h.y() * h.y() + h.z() * h.z())).epsilon(0.01));
  CHECK(c.inertia.z() == Approx(m / 3 * (h.x() * h.x() + h.y() * h.y())).epsilon(0.01));
  // Ellipsoid (n = 2): V = 4/3 pi abc, I_xx = m (b^2 + c^2) / 5.
  const SuperquadricMass e = superquadric_mass(h, 2.0, rho);
  CHECK(e.volume == Approx(4.0 / 3.0 * kPi * h.prod()).epsilon(1e-12));
  CHECK(e.inertia.x() == Approx(e.mass * (h.y() * h.y() + h.z() * h.z()) / 5).epsilon(1e-12));
}

TEST_CASE("super-quadric volume and inertia agree with Monte Carlo integration", "[superquadric]") {
  Random rng(2);
  for (double n : {2.5, 3.7, 5.0}) {
    const Vec3 h(0.8e-3, 0.7e-3, 0.64e-3);
    const SuperquadricMass exact = superquadric_mass(h, n, 1.0);
    const int samples = 2000000;
    double inside = 0;
    Vec3 second = Vec3::Zero();  // sum of x^2, y^2, z^2 over inside points
    for (int k = 0; k < samples; ++k) {
      const Vec3 p(rng.uniform(-1, 1) * h.x(), rng.uniform(-1, 1) * h.y(), rng.uniform(-1, 1) * h.z());
      if (std::pow(std::abs(p.x() / h.x()), n) + std::pow(std::abs(p.y() / h.y()), n) + std::pow(std::abs(p.z() / h.z()), n) <= 1) {
        inside += 1;
        second += p.cwiseProduct(p);
      }
    }
    const double box = 8 * h.prod();
    const double V = inside / samples * box;
    const Vec3 M2 = second / samples * box;  // integrals of x^2, y^2, z^2 (density 1)
    INFO("n = " << n);
    CHECK(V == Approx(exact.volume).epsilon(0.005));
    CHECK(M2.y() + M2.z() == Approx(exact.inertia.x()).epsilon(0.005));
    CHECK(M2.x() + M2.z() == Approx(exact.inertia.y()).epsilon(0.005));
    CHECK(M2.x() + M2.y() == Approx(exact.inertia.z()).epsilon(0.005));
  }
}

TEST_CASE("the bounding sphere and box contain the grain and touch it", "[superquadric]") {
  Random rng(3);
  for (double n : {2.0, 2.5, 4.0, 8.0}) {
    const Vec3 h(1.0, 0.8, 0.9);
    const double R = superquadric_bound_radius(h, n);
    double farthest = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const Vec3 s = superquadric_support(h, n, d);  // a surface point
      farthest = std::max(farthest, s.norm());
      CHECK((s.cwiseAbs().array() <= h.array() * (1 + 1e-12)).all());  // inside the box
    }
    INFO("n = " << n);
    CHECK(farthest <= R * (1 + 1e-9));
    CHECK(farthest >= R * 0.999);
  }
}
