// Super-quadric contact geometry against hand-computed configurations: blocky cubes face to
// face, edge to face and corner to face; an ellipsoid on a plane; symmetry, continuity and the
// sphere limit.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/sphere_geometry.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_geometry.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

SqBody body(const Vec3& c, const Quat& q, const Vec3& h, double n) {
  return SqBody(c, q.toRotationMatrix(), h, n, superquadric_bound_radius(h, n),
                n == 2.0 && h.x() == h.y() && h.y() == h.z());
}

ContactGeometry pair(const SqBody& a, const SqBody& b) {
  SuperquadricWarmStart warm;
  ContactGeometry g;
  REQUIRE(superquadric_pair(a, b, warm, g) == SqResult::Touching);
  return g;
}

constexpr double kH = 1e-3;   // cube half side
constexpr double kN = 40.0;   // blockiness: a cube with slightly rounded edges

}  // namespace

TEST_CASE("two blocky cubes face to face overlap by the gap deficit along the face normal", "[superquadric]") {
  const double overlap = 2e-5;
  const SqBody a = body(Vec3::Zero(), Quat::Identity(), Vec3::Constant(kH), kN);
  const SqBody b = body(Vec3(2 * kH - overlap, 0.3e-3, -0.2e-3), Quat::Identity(), Vec3::Constant(kH), kN);
  const ContactGeometry g = pair(b, a);  // normal from a into b: +x
  CHECK(g.normal.x() == Approx(1.0).margin(1e-6));
  CHECK(g.overlap == Approx(overlap).epsilon(0.02));
  CHECK(g.point.x() == Approx(kH - 0.5 * overlap).margin(1e-6));
}

TEST_CASE("a cube edge and a cube corner pressed onto a cube face", "[superquadric]") {
  const SqBody base = body(Vec3::Zero(), Quat::Identity(), Vec3::Constant(kH), kN);
  // The super-quadric's edges and corners are rounded: along the face diagonal its surface is at
  // y = z = h 2^(-1/n), along the body diagonal at x = y = z = h 3^(-1/n).
  const double edge = std::sqrt(2.0) * kH * std::pow(2.0, -1.0 / kN);
  const double corner = std::sqrt(3.0) * kH * std::pow(3.0, -1.0 / kN);
  const double pen = 2e-5;
  {  // edge down: rotated 45 deg about x
    const Quat q(Eigen::AngleAxisd(kPi / 4, Vec3::UnitX()));
    const SqBody top = body(Vec3(0.2e-3, kH + edge - pen, 0), q, Vec3::Constant(kH), kN);
    const ContactGeometry g = pair(top, base);
    CHECK(g.normal.y() == Approx(1.0).margin(1e-6));
    CHECK(g.overlap == Approx(pen).epsilon(0.01));
    CHECK(g.point.y() == Approx(kH - 0.5 * pen).margin(0.01 * pen));
  }
  {  // corner down: the body diagonal vertical
    const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3(0, -1, 0));
    const SqBody top = body(Vec3(0.1e-3, kH + corner - pen, 0.1e-3), q, Vec3::Constant(kH), kN);
    const ContactGeometry g = pair(top, base);
    CHECK(g.normal.y() == Approx(1.0).margin(1e-6));
    CHECK(g.overlap == Approx(pen).epsilon(0.01));
    CHECK(g.point.x() == Approx(0.1e-3).margin(1e-6));
  }
}

TEST_CASE("an ellipsoid on a plane penetrates by its support depth", "[superquadric]") {
  // Support of an ellipsoid along unit n: h(n) = sqrt(sum a_i^2 n_i^2).
  const Vec3 h(1.2e-3, 0.8e-3, 0.5e-3);
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const SqBody e = body(Vec3(0, 0, 0), q, h, 2.0);
  const Vec3 n_body = q.conjugate() * Vec3::UnitY();
  const double support = std::sqrt((h.cwiseProduct(n_body)).squaredNorm());
  const double pen = 3e-5;
  ContactGeometry g;
  REQUIRE(superquadric_plane(e, Vec3(0, -support + pen, 0), Vec3::UnitY(), g) == SqResult::Touching);
  CHECK(g.overlap == Approx(pen).epsilon(1e-9));
  CHECK(g.normal.y() == Approx(1.0));
}

TEST_CASE("super-quadric contacts are symmetric and continuous", "[superquadric]") {
  const Quat qa(Eigen::AngleAxisd(0.3, Vec3(0, 1, 1).normalized()));
  const Quat qb(Eigen::AngleAxisd(1.1, Vec3(1, 0, 2).normalized()));
  const Vec3 ha(0.8e-3, 0.7e-3, 0.65e-3), hb(0.6e-3, 0.55e-3, 0.5e-3);
  double previous = -1;
  for (int k = 0; k <= 40; ++k) {
    const Vec3 cb(1.3e-3 - 1e-6 * k, 0.2e-3, 0.1e-3);
    const SqBody a = body(Vec3::Zero(), qa, ha, 3.3), b = body(cb, qb, hb, 4.6);
    SuperquadricWarmStart wab, wba;
    ContactGeometry ab, ba;
    const SqResult r1 = superquadric_pair(a, b, wab, ab), r2 = superquadric_pair(b, a, wba, ba);
    REQUIRE(r1 == r2);
    if (r1 != SqResult::Touching) continue;
    // Equal to the solver's convergence tolerance (1e-11 of the grain size in the midway point).
    CHECK((ab.normal + ba.normal).norm() < 1e-7);
    CHECK(ab.overlap == Approx(ba.overlap).epsilon(1e-6));
    CHECK((ab.point - ba.point).norm() < 1e-7 * ha.x());
    // Continuity: the overlap grows smoothly, about 1 um per 1 um of approach along x.
    if (previous >= 0) CHECK(ab.overlap - previous == Approx(1e-6).epsilon(0.5));
    previous = ab.overlap;
  }
  CHECK(previous > 0);
}

TEST_CASE("the super-quadric solver reproduces the sphere contact for n = 2, a = b = c", "[superquadric]") {
  const double r1 = 0.6e-3, r2 = 0.5e-3;
  SqBody a = body(Vec3(0.1e-3, 0, 0), Quat::Identity(), Vec3::Constant(r1), 2.0);
  SqBody b = body(Vec3(1.0e-3, 0.3e-3, -0.1e-3), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())), Vec3::Constant(r2), 2.0);
  a.sphere = b.sphere = false;  // force the general super-quadric path
  ContactGeometry s;
  REQUIRE(sphere_sphere(a.centre, r1, b.centre, r2, s));
  const ContactGeometry g = pair(a, b);
  CHECK((g.normal - s.normal).norm() < 1e-12);
  CHECK(g.overlap == Approx(s.overlap).epsilon(1e-10));
  CHECK((g.point - s.point).norm() < 1e-14);
}
