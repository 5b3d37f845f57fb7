// The shape functions the contact tests are built on, against the C library's pow: the gauge
// G = (sum |y_i / a_i|^n)^(1/n) with its gradient, a pair's gauges taken together (gauge_pair,
// one 8-lane power for both grains' axes and one n-th root for both), and the support point
// (the surface point whose outward normal is a given direction). All three run on the
// polynomial log2/exp2 of fast_pow.hpp.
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

SqBody random_body(std::mt19937& rng, const Vec3& centre) {
  const test::PaperGrainShape s = test::random_paper_shape(rng);
  return SqBody(centre, s.q.toRotationMatrix(), s.half_axes, s.n, superquadric_bound_radius(s.half_axes, s.n), false);
}

// G and grad G by the definition, with std::pow.
double reference_gauge(const SqBody& b, const Vec3& x, Vec3* grad = nullptr) {
  const Vec3 y = b.rotation.transpose() * (x - b.centre);
  double f = 0;
  for (int i = 0; i < 3; ++i) f += std::pow(std::abs(y[i]) / b.half_axes[i], b.n);
  const double g = std::pow(f, 1.0 / b.n);
  if (grad) {
    Vec3 gb;
    for (int i = 0; i < 3; ++i)
      gb[i] = std::copysign(std::pow(std::abs(y[i]) / b.half_axes[i], b.n - 1.0), y[i]) / b.half_axes[i];
    *grad = b.rotation * (gb * std::pow(f, 1.0 / b.n - 1.0));
  }
  return g;
}

}  // namespace

TEST_CASE("gauges of the paper's grains agree with the definition, alone and in pairs", "[superquadric]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.3, 1.7);
  double worst_g = 0, worst_grad = 0, worst_pair = 0;
  for (int k = 0; k < 2000; ++k) {
    const SqBody a = random_body(rng, Vec3::Zero());
    const SqBody b = random_body(rng, 1.5 * a.bound * random_direction(rng));
    // Points from well inside to well outside both grains.
    const Vec3 x = u(rng) * a.bound * random_direction(rng);
    Vec3 grad_ref;
    const double g_ref = reference_gauge(a, x, &grad_ref);
    const Gauge ga = gauge(a, x, true);
    worst_g = std::max(worst_g, std::abs(ga.g - g_ref) / g_ref);
    worst_grad = std::max(worst_grad, (ga.grad - grad_ref).norm() / grad_ref.norm());
    Gauge pa, pb;
    gauge_pair(a, b, x, true, pa, pb);
    const Gauge gb = gauge(b, x, true);
    worst_pair = std::max({worst_pair, std::abs(pa.g - ga.g) / ga.g, std::abs(pb.g - gb.g) / gb.g,
                           (pa.grad - ga.grad).norm() / ga.grad.norm(), (pb.grad - gb.grad).norm() / gb.grad.norm(),
                           (pa.hess - ga.hess).norm() / ga.hess.norm(), (pb.hess - gb.hess).norm() / gb.hess.norm()});
  }
  INFO("worst relative errors: G " << worst_g << ", grad G " << worst_grad << ", pair vs single " << worst_pair);
  // A few ulp times the size of n log2 of the axis ratios (fast_pow.hpp); measured 4.4e-16 and
  // 9.0e-16.
  CHECK(worst_g < 4e-15);
  CHECK(worst_grad < 1e-14);
  // The same arithmetic lane by lane: the pair's gauges are each grain's own.
  CHECK(worst_pair == 0.0);
}

TEST_CASE("support points lie on the surface with their outward normal along the direction", "[superquadric]") {
  std::mt19937 rng(12);
  double worst_surface = 0, worst_normal = 0, worst_dual = 0;
  for (int k = 0; k < 2000; ++k) {
    const SqBody b = random_body(rng, Vec3::Zero());
    const Vec3 d = random_direction(rng);
    const Vec3 s = superquadric_support(b.half_axes, b.n, d);  // body frame
    const SqBody body_frame(Vec3::Zero(), Mat3::Identity(), b.half_axes, b.n, b.bound, false);
    Vec3 grad;
    worst_surface = std::max(worst_surface, std::abs(reference_gauge(body_frame, s, &grad) - 1.0));
    worst_normal = std::max(worst_normal, grad.normalized().cross(d).norm());
    // The support point is the farthest along d: no other surface point reaches further.
    const Vec3 other = superquadric_support(b.half_axes, b.n, random_direction(rng));
    worst_dual = std::max(worst_dual, (other - s).dot(d) / b.bound);
  }
  INFO("worst |G - 1| " << worst_surface << ", normal off d by " << worst_normal << " rad, beyond by " << worst_dual);
  // Measured 3.3e-16 and 5.7e-16.
  CHECK(worst_surface < 4e-15);
  CHECK(worst_normal < 1e-14);
  CHECK(worst_dual <= 1e-15);
}
