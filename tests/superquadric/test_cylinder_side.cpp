// A super-quadric against the inside of a cylinder: the contact is the grain's point farthest
// from the axis, found by iterating the support point along the radial direction. Checked: the
// point is a fixed point of that iteration (on the surface, its surface normal radial, no sampled
// surface point farther out), and a start from
// last step's direction (the warm start the wall contacts keep) or from any nearby direction ends
// at the same contact as the cold start from the centre's radial direction.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_geometry.hpp"
#include "dem/wall.hpp"
#include "paper_grains.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

constexpr double kRadius = 0.0375, kHalfLength = 0.1;  // the paper's container
const Vec3 kOrigin(0.01, -0.02, 0.003);
const Vec3 kAxis = Vec3(0.2, 0.1, 1.0).normalized();

SqBody body(const Vec3& c, const Quat& q, const test::PaperGrainShape& s) {
  return SqBody(c, q.toRotationMatrix(), s.half_axes, s.n, superquadric_bound_radius(s.half_axes, s.n), false);
}

Vec3 radial(const Vec3& p) {
  const Vec3 d = p - kOrigin;
  return d - d.dot(kAxis) * kAxis;
}

// A grain pressed into the wall: its centre a random fraction of its bound inside the shell.
SqBody grain_at_wall(std::mt19937& rng, const test::PaperGrainShape& s) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 side = radial(kOrigin + test::random_direction(rng)).normalized();
  const double bound = superquadric_bound_radius(s.half_axes, s.n);
  const Vec3 c = kOrigin + (kRadius - bound * (0.5 + 0.45 * u(rng))) * side + 0.05 * (u(rng) - 0.5) * kAxis;
  return body(c, s.q, s);
}

}  // namespace

TEST_CASE("the cylinder-side contact is the grain's point farthest from the axis", "[superquadric]") {
  std::mt19937 rng(41);
  int touching = 0;
  double worst_radial = 0, worst_surface = 0;
  for (int t = 0; t < 400; ++t) {
    const test::PaperGrainShape s = test::random_paper_shape(rng);
    const SqBody a = grain_at_wall(rng, s);
    ContactGeometry g;
    if (superquadric_cylinder_side(a, kOrigin, kAxis, kRadius, kHalfLength, g) != SqResult::Touching) continue;
    ++touching;
    const Vec3 deepest = g.point - 0.5 * g.overlap * g.normal;  // the grain's surface point
    // Radial: the normal points back along the radius through the deepest point.
    worst_radial = std::max(worst_radial, (radial(deepest).normalized() + g.normal).norm());
    // On the surface, with its outward surface normal along -g.normal.
    const Gauge G = gauge(a, deepest, false);
    worst_surface = std::max(worst_surface, std::abs(G.g - 1.0));
    worst_radial = std::max(worst_radial, (G.grad.normalized() + g.normal).norm());
    // No sampled surface point lies farther out (directions around the contact's).
    for (int k = 0; k < 40; ++k) {
      const Vec3 d = (-g.normal + 0.3 * test::random_direction(rng)).normalized();
      const Vec3 p = a.centre + a.rotation * superquadric_support(s.half_axes, s.n, a.rotation.transpose() * d);
      CHECK(radial(p).norm() <= radial(deepest).norm() + 1e-15);
    }
  }
  CHECK(touching > 350);
  CHECK(worst_radial < 1e-5);
  CHECK(worst_surface < 1e-12);
}

TEST_CASE("a warm-started cylinder-side contact ends where the cold start ends", "[superquadric]") {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  double worst_depth = 0, worst_normal = 0;
  for (int t = 0; t < 400; ++t) {
    const test::PaperGrainShape s = test::random_paper_shape(rng);
    const SqBody a = grain_at_wall(rng, s);
    CylinderSideWarmStart warm;
    ContactGeometry g0;
    if (superquadric_cylinder_side(a, kOrigin, kAxis, kRadius, kHalfLength, g0, &warm) != SqResult::Touching) {
      CHECK(warm.known);  // within reach but apart: where its farthest point is, is kept too
      continue;
    }
    // It keeps the contact's outward direction, relative to the centre's radial direction.
    const Vec3 u_centre = radial(a.centre).normalized(), w_centre = kAxis.cross(u_centre);
    REQUIRE(warm.known);
    CHECK(((u_centre + warm.offset * w_centre).normalized() + g0.normal).norm() < 1e-15);
    // One step later: moved by a few micrometres and turned by a milliradian; also restarted
    // from a direction several degrees off (a stale or carried-over warm start), and with a
    // drift far too large.
    const Quat turn(Eigen::AngleAxisd(1e-3, test::random_direction(rng)));
    const SqBody b = body(a.centre + 3e-6 * test::random_direction(rng), turn * s.q, s);
    ContactGeometry cold, warmed, off, drifted;
    const SqResult rc = superquadric_cylinder_side(b, kOrigin, kAxis, kRadius, kHalfLength, cold);
    CylinderSideWarmStart w = warm;
    const SqResult rw = superquadric_cylinder_side(b, kOrigin, kAxis, kRadius, kHalfLength, warmed, &w);
    CylinderSideWarmStart w_off{warm.offset + 0.1 * u(rng), 0.0, true};
    const SqResult ro = superquadric_cylinder_side(b, kOrigin, kAxis, kRadius, kHalfLength, off, &w_off);
    CylinderSideWarmStart w_bad{warm.offset, 0.05 * u(rng), true};
    const SqResult rb = superquadric_cylinder_side(b, kOrigin, kAxis, kRadius, kHalfLength, drifted, &w_bad);
    REQUIRE(rc == rw);
    REQUIRE(rc == ro);
    REQUIRE(rc == rb);
    if (rc != SqResult::Touching) continue;
    ++compared;
    for (const ContactGeometry* g : {&warmed, &off, &drifted}) {
      worst_depth = std::max(worst_depth, std::abs(g->overlap - cold.overlap));
      worst_normal = std::max(worst_normal, (g->normal - cold.normal).norm());
    }
  }
  CHECK(compared > 350);
  // The iteration stops once the direction moves by < 1e-6; the depth error is second order in it.
  CHECK(worst_depth < 1e-13);
  CHECK(worst_normal < 1e-6);
}

TEST_CASE("a cylinder-side warm start is dropped once the grain is out of the wall's reach", "[superquadric]") {
  std::mt19937 rng(47);
  const test::PaperGrainShape s = test::random_paper_shape(rng);
  const SqBody a = grain_at_wall(rng, s);
  CylinderSideWarmStart warm;
  ContactGeometry g;
  REQUIRE(superquadric_cylinder_side(a, kOrigin, kAxis, kRadius, kHalfLength, g, &warm) == SqResult::Touching);
  REQUIRE(warm.known);
  const Vec3 inward = -radial(a.centre).normalized();
  const SqBody away = body(a.centre + 2.0 * superquadric_bound_radius(s.half_axes, s.n) * inward, s.q, s);
  CHECK(superquadric_cylinder_side(away, kOrigin, kAxis, kRadius, kHalfLength, g, &warm) == SqResult::Apart);
  CHECK(!warm.known);
}

TEST_CASE("a grain clear of the cylinder side is skipped only while it cannot have reached it", "[superquadric]") {
  // The cylinder's frame: axis z through the origin (as Wall keeps it).
  const Quat frame = rotation_from_z(kAxis);
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int clear = 0, skipped = 0, turned_onto_wall = 0;
  double worst_excess = -1;
  for (int t = 0; t < 3000; ++t) {
    const test::PaperGrainShape s = test::random_paper_shape(rng);
    const double bound = superquadric_bound_radius(s.half_axes, s.n);
    // A grain near the side, its centre 0.5-1.5 bounds in from it.
    const Vec3 side = radial(kOrigin + test::random_direction(rng)).normalized();
    Vec3 c = kOrigin + (kRadius - bound * (0.5 + u(rng))) * side + 0.05 * (u(rng) - 0.5) * kAxis;
    CylinderSideWarmStart warm;
    ContactGeometry g;
    if (superquadric_cylinder_side(body(c, s.q, s), kOrigin, kAxis, kRadius, kHalfLength, g, &warm) != SqResult::Apart)
      continue;
    if (t % 2 == 0 && warm.farthest >= 0) {
      // Every other grain moved out until it is within 0.01 bound of the wall, where a turn
      // alone can bring it onto it.
      c += (kRadius - warm.farthest - 0.01 * bound * u(rng)) * side;
      if (superquadric_cylinder_side(body(c, s.q, s), kOrigin, kAxis, kRadius, kHalfLength, g, &warm) != SqResult::Apart)
        continue;
    }
    const SqBody a = body(c, s.q, s);
    REQUIRE(warm.farthest >= 0);
    ++clear;
    // The recorded distance is the farthest of any surface point (sampled around the outward
    // direction). The search settles the direction to ~1e-6, so it may fall short of the true
    // farthest by ~1e-12 R, far inside side_out_of_reach's margin of 1e-9 R.
    double sampled = 0;
    for (int k = 0; k < 100; ++k) {
      const Vec3 d = (side + 0.3 * test::random_direction(rng)).normalized();
      sampled = std::max(sampled, radial(a.centre + a.rotation * superquadric_support(s.half_axes, s.n, a.rotation.transpose() * d)).norm());
    }
    worst_excess = std::max(worst_excess, sampled - warm.farthest);
    warm.centre_local = frame.conjugate() * (c - kOrigin);
    warm.turn_local = frame.conjugate() * s.q;
    // Then a move of up to 0.3 bound (0.003 bound for those near the wall) and a turn of up to 0.3 rad.
    const Vec3 shift = (t % 2 == 0 ? 0.003 : 0.3) * bound * u(rng) * test::random_direction(rng);
    const Quat q = (Quat(Eigen::AngleAxisd(0.3 * u(rng), test::random_direction(rng))) * s.q).normalized();
    const Vec3 c1 = c + shift;
    const Quat turn = frame.conjugate() * q;
    const SqBody moved = body(c1, q, s);
    CylinderSideWarmStart fresh;
    const bool touches = superquadric_cylinder_side(moved, kOrigin, kAxis, kRadius, kHalfLength, g, &fresh) != SqResult::Apart;
    // A bound that left out the turn would skip these, and miss their contact.
    turned_onto_wall += touches && warm.farthest + shift.norm() < kRadius;
    if (!side_out_of_reach(warm, frame.conjugate() * (c1 - kOrigin), turn, bound, kRadius)) continue;
    ++skipped;
    CHECK(!touches);  // skipped: clear of the wall by the search from scratch
    CHECK(fresh.farthest < kRadius);
  }
  CHECK(clear > 1500);
  // The bound is not vacuous: a good share of the moved grains are skipped.
  CHECK(skipped > clear / 8);
  CHECK(turned_onto_wall > 0);
  CHECK(worst_excess < 1e-13);
}

TEST_CASE("the side clearance: no reference, the margin, the sign of the quaternion, a shift and a turn", "[superquadric]") {
  CylinderSideWarmStart none;
  CHECK(!side_out_of_reach(none, Vec3::Zero(), Quat::Identity(), 1e-3, kRadius));
  // An unmoved grain whose farthest point was just inside the wall is skipped; one at it, not.
  CylinderSideWarmStart kept;
  kept.farthest = kRadius - 1e-7;
  CHECK(side_out_of_reach(kept, Vec3::Zero(), Quat::Identity(), 1e-3, kRadius));
  kept.farthest = kRadius;
  CHECK(!side_out_of_reach(kept, Vec3::Zero(), Quat::Identity(), 1e-3, kRadius));
  // The sign of the quaternion does not count as a turn.
  kept.farthest = kRadius - 1e-7;
  CHECK(side_out_of_reach(kept, Vec3::Zero(), Quat(-1, 0, 0, 0), 1e-3, kRadius));
  // A shift of 1e-7 uses up the room; a turn of 1e-4 rad of a 1 mm grain (1e-7 m) does too.
  CHECK(!side_out_of_reach(kept, Vec3(1e-7, 0, 0), Quat::Identity(), 1e-3, kRadius));
  CHECK(!side_out_of_reach(kept, Vec3::Zero(), Quat(Eigen::AngleAxisd(1e-4, Vec3::UnitX())), 1e-3, kRadius));
}
