// The overlap of a super-quadric contact is measured between two surface points on the normal
// line through the midway point (superquadric_contact.cpp). Shallow exits are taken from the
// midway solve's second-order expansion without a check, so this asserts that the points
// handed to the force law lie on the two surfaces, for the paper's shapes, at overlaps from
// 1e-6 to 3e-2 of the grain, both for cold solves and for warm ones after the grains have
// moved as much as they do in one step of a run.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_geometry.hpp"
#include "paper_grains.hpp"

using namespace drumroll;
using namespace drumroll::dem;
using drumroll::test::random_direction;

namespace {

struct Grain {
  Vec3 x = Vec3::Zero(), h;
  Quat q;
  double n;
  SqBody body() const { return SqBody(x, q.toRotationMatrix(), h, n, superquadric_bound_radius(h, n), false); }
};

Grain random_grain(std::mt19937& rng) {
  const test::PaperGrainShape shape = test::random_paper_shape(rng);
  Grain g;
  g.h = shape.half_axes, g.n = shape.n, g.q = shape.q;
  return g;
}

SqResult solve(const Grain& a, const Grain& b, SuperquadricWarmStart& warm, ContactGeometry& g) {
  return superquadric_pair(a.body(), b.body(), warm, g);
}

// Centre distance along `dir` at which B first touches A (bisection on cold solves).
double touching_distance(const Grain& a, Grain b, const Vec3& dir) {
  double lo = 0, hi = 2.0 * (superquadric_bound_radius(a.h, a.n) + superquadric_bound_radius(b.h, b.n));
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    b.x = mid * dir;
    SuperquadricWarmStart warm;
    ContactGeometry g;
    (solve(a, b, warm, g) == SqResult::Touching ? lo : hi) = mid;
  }
  return hi;
}

// Signed distance of p outside the grain's surface, to first order in G - 1.
double off_surface(const Grain& grain, const Vec3& p) {
  const Gauge q = gauge(grain.body(), p, false);
  return (q.g - 1.0) / q.grad.norm();
}

// Worst off-surface distance of the two points, against a tolerance of 1e-5 of the overlap plus
// 1e-10 of the grain (the midway solve's error floor, which shows where the overlap is ~1e-6 of
// the grain). Measured: 0.11 of it for cold solves, 0.49 for warm ones; exits taken from a
// first-order expansion of the gauges reach 930 times it, trusting the guess up to 0.1 of the
// grain 1.6 times.
struct Worst {
  double ratio = 0;  // |off-surface distance| / tolerance
  void check(const Grain& a, const Grain& b, const ContactGeometry& g, double size) {
    const Vec3 on_a = g.point - 0.5 * g.overlap * g.normal, on_b = g.point + 0.5 * g.overlap * g.normal;
    const double tolerance = 1e-5 * g.overlap + 1e-10 * size;
    ratio = std::max({ratio, std::abs(off_surface(a, on_a)) / tolerance, std::abs(off_surface(b, on_b)) / tolerance});
  }
};

}  // namespace

TEST_CASE("super-quadric contacts measure their overlap between points on both surfaces", "[superquadric]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Worst cold, warm_solves;
  int pairs = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Grain a = random_grain(rng);
    Grain b = random_grain(rng);
    const Vec3 dir = random_direction(rng);
    const double size = std::min(a.h.maxCoeff(), b.h.maxCoeff());
    const double depth = size * std::pow(10.0, -6.0 + 4.5 * u(rng));  // 1e-6 .. 3e-2 of the grain
    b.x = (touching_distance(a, b, dir) - depth) * dir;
    SuperquadricWarmStart warm;
    ContactGeometry g;
    REQUIRE(solve(a, b, warm, g) == SqResult::Touching);
    cold.check(a, b, g, size);
    // Ten steps of a run: B moves by up to 1e-3 of the grain and turns by up to 1e-3 rad per
    // step, keeping roughly its depth; each solve starts from the last one's midway point.
    for (int step = 0; step < 10; ++step) {
      const Vec3 shift = 1e-3 * size * random_direction(rng);
      b.x += shift - shift.dot(dir) * dir;
      b.q = (Quat(Eigen::AngleAxisd(1e-3 * u(rng), random_direction(rng))) * b.q).normalized();
      const SqResult r = solve(a, b, warm, g);
      REQUIRE(r != SqResult::Failed);
      if (r == SqResult::Touching) warm_solves.check(a, b, g, size);
    }
    ++pairs;
  }
  INFO("worst off-surface distance / tolerance: cold " << cold.ratio << ", warm " << warm_solves.ratio);
  CHECK(pairs == 150);
  CHECK(cold.ratio < 1.0);
  CHECK(warm_solves.ratio < 1.0);
}
