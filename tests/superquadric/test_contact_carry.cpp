// Carried contact geometry (carry_superquadric_contact): a touching pair's last exact normal,
// point and overlap, moved with the grains for a step, against an exact solve at the moved
// poses. The overlap's error is second order in the surfaces' relative motion s (a first-order
// mistake, a wrong sign or lever arm, would show as an error ~ s), the normal's first order; a
// pair moving as one rigid body keeps its geometry exactly; and the limits send the pair back to
// an exact solve.
#include <catch2/catch.hpp>
#include <random>

#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_geometry.hpp"
#include "paper_grains.hpp"

using namespace drumroll;
using namespace drumroll::dem;
using namespace drumroll::test;

namespace {

SqBody body(const Vec3& c, const Quat& q, const Vec3& h, double n) {
  return SqBody(c, q.toRotationMatrix(), h, n, superquadric_bound_radius(h, n), false);
}

struct Grain {
  PaperGrainShape shape;
  Vec3 centre;
  SqBody at() const { return body(centre, shape.q, shape.half_axes, shape.n); }
};

// Two random paper grains along a random direction, pressed `depth` (of the smaller bounding
// radius) past the distance where they first touch, and solved exactly: the warm start a
// touching pair carries from.
struct TouchingPair {
  Grain a, b;
  SuperquadricWarmStart warm;
  ContactGeometry g;
};
TouchingPair touching_pair(std::mt19937& rng, double depth) {
  TouchingPair p{{random_paper_shape(rng), Vec3::Zero()}, {random_paper_shape(rng), Vec3::Zero()}, {}, {}};
  const Vec3 dir = random_direction(rng);
  const double size = std::min(p.a.at().bound, p.b.at().bound);
  double touch = 0, apart = p.a.at().bound + p.b.at().bound;  // centre distances that touch / do not
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (touch + apart);
    p.b.centre = mid * dir;
    SuperquadricWarmStart cold;
    ContactGeometry g;
    (superquadric_pair(p.a.at(), p.b.at(), cold, g) == SqResult::Touching ? touch : apart) = mid;
  }
  p.b.centre = (touch - depth * size) * dir;
  REQUIRE(superquadric_pair(p.a.at(), p.b.at(), p.warm, p.g) == SqResult::Touching);
  return p;
}

struct Exact {
  SqResult result;
  ContactGeometry g;
};
Exact exact(const SqBody& a, const SqBody& b) {
  SuperquadricWarmStart cold;
  Exact e{SqResult::Apart, {}};
  e.result = superquadric_pair(a, b, cold, e.g);
  return e;
}

// Each grain's velocity and angular velocity, random, so that its surface points move by about
// `motion` of the smaller bounding radius in one step dt (half by translation, half by turning).
struct Motion {
  Vec3 v, omega;
};
Motion random_motion(std::mt19937& rng, double motion, double size, double bound, double dt) {
  return {random_direction(rng) * (0.5 * motion * size / dt), random_direction(rng) * (0.5 * motion * size / (bound * dt))};
}

// The grain after one step of that motion.
Grain moved(const Grain& g, const Motion& m, double dt) {
  Grain out = g;
  out.centre += dt * m.v;
  out.shape.q = (Quat(Eigen::AngleAxisd(dt * m.omega.norm(), m.omega.normalized())) * g.shape.q).normalized();
  return out;
}

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

const CarryLimits kAlways{10, 1.0};  // limits that never stop a one-step carry here

}  // namespace

TEST_CASE("a carried contact is the exact one to second order in the surfaces' motion", "[superquadric]") {
  std::mt19937 rng(20261218);
  const double dt = 2e-6;
  // For each pair, the overlap's error over motion^2 size at two motions a decade apart: bounded
  // by the same constant at both (second order). Measured: worst 8.3 and 2.8 (200 pairs); a
  // first-order mistake gives ~1/motion (a sign flipped: 10 failures; no lever arms: 103).
  double worst_overlap[2] = {0, 0}, worst_normal[2] = {0, 0}, worst_point[2] = {0, 0};
  const double motions[2] = {1e-4, 1e-3};
  for (int trial = 0; trial < 200; ++trial) {
    const TouchingPair p = touching_pair(rng, 3e-3);
    const double size = std::min(p.a.at().bound, p.b.at().bound);
    for (int m = 0; m < 2; ++m) {
      std::mt19937 motion_rng(trial);  // the same directions at both motions
      const Motion ma = random_motion(motion_rng, motions[m], size, p.a.at().bound, dt);
      const Motion mb = random_motion(motion_rng, motions[m], size, p.b.at().bound, dt);
      const Grain a1 = moved(p.a, ma, dt), b1 = moved(p.b, mb, dt);
      const SqBody A = a1.at(), B = b1.at();
      const Exact e = exact(A, B);
      SuperquadricWarmStart warm = p.warm;
      ContactGeometry carried;
      const bool ok = carry_superquadric_contact(A, B, {A.centre, ma.v, ma.omega, A.bound},
                                                 {B.centre, mb.v, mb.omega, B.bound}, dt, kAlways, warm, carried);
      // Pressed in by more than either motion moves them: touching before and after.
      REQUIRE(e.result == SqResult::Touching);
      REQUIRE(ok);
      const double scale = motions[m] * motions[m] * size;
      worst_overlap[m] = std::max(worst_overlap[m], std::abs(carried.overlap - e.g.overlap) / scale);
      worst_normal[m] = std::max(worst_normal[m], angle(carried.normal, e.g.normal) / motions[m]);
      worst_point[m] = std::max(worst_point[m], (carried.point - e.g.point).norm() / (motions[m] * size));
      CHECK(warm.carried_steps == 1);
      // Unit length again after the single-precision store (one Newton step: error < 2e-14).
      CHECK(std::abs(carried.normal.norm() - 1.0) < 1e-13);
    }
  }
  INFO("overlap error / (motion^2 size): " << worst_overlap[0] << ", " << worst_overlap[1]);
  INFO("normal error / motion [rad]: " << worst_normal[0] << ", " << worst_normal[1]);
  INFO("point error / (motion size): " << worst_point[0] << ", " << worst_point[1]);
  for (int m = 0; m < 2; ++m) {
    CHECK(worst_overlap[m] < 20.0);
    CHECK(worst_normal[m] < 5.0);  // first order, measured 2.1
    CHECK(worst_point[m] < 5.0);   // first order, measured 1.4
  }
}

TEST_CASE("a pair moving as one rigid body carries its geometry unchanged", "[superquadric]") {
  std::mt19937 rng(7);
  const double dt = 2e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const TouchingPair p = touching_pair(rng, 2e-4);
    const Vec3 v = 0.3 * random_direction(rng), omega = 40.0 * random_direction(rng);
    // Rigid: each grain's velocity is that of the common body at its centre.
    const Motion ma{v, omega}, mb{v + omega.cross(p.b.centre - p.a.centre), omega};
    const Grain a1 = moved(p.a, ma, dt), b1 = moved(p.b, mb, dt);
    SuperquadricWarmStart warm = p.warm;
    ContactGeometry carried;
    const SqBody A = a1.at(), B = b1.at();
    REQUIRE(carry_superquadric_contact(A, B, {A.centre, ma.v, ma.omega, A.bound}, {B.centre, mb.v, mb.omega, B.bound},
                                       dt, kAlways, warm, carried));
    // Second order: the centres' finite turn over the step, ~ (omega dt)^2 of the distance.
    CHECK(carried.overlap == Approx(p.g.overlap).epsilon(1e-4));
    // The normal turned with the pair: what the exact solve finds there (to its own accuracy).
    const Exact e = exact(A, B);
    REQUIRE(e.result == SqResult::Touching);
    CHECK(angle(carried.normal, e.g.normal) < 1e-6);
    CHECK(carried.overlap == Approx(e.g.overlap).epsilon(1e-4));
  }
}

TEST_CASE("a carried contact goes back to an exact solve at its limits", "[superquadric]") {
  std::mt19937 rng(11);
  const double dt = 2e-6;
  const TouchingPair p = touching_pair(rng, 2e-4);
  const SqBody A = p.a.at(), B = p.b.at();
  const double size = std::min(A.bound, B.bound);
  const StepMotion still_a{A.centre, Vec3::Zero(), Vec3::Zero(), A.bound}, still_b{B.centre, Vec3::Zero(), Vec3::Zero(), B.bound};
  ContactGeometry g;

  SECTION("a solve leaves a geometry to carry, and the carry counts its steps") {
    CHECK(p.warm.carried_steps == 0);
    CHECK(p.warm.carried_motion == 0);
    CHECK_FALSE(p.warm.normal_body.isZero());
    CHECK(p.warm.slack == -p.g.overlap);  // where the carry reads the last overlap
    SuperquadricWarmStart warm = p.warm;
    const CarryLimits three{3, 1e-3};
    for (int step = 1; step <= 3; ++step) {
      REQUIRE(carry_superquadric_contact(A, B, still_a, still_b, dt, three, warm, g));
      CHECK(warm.carried_steps == step);
      CHECK(g.overlap == p.g.overlap);  // nothing moved
      CHECK(warm.slack == -g.overlap);
    }
    CHECK_FALSE(carry_superquadric_contact(A, B, still_a, still_b, dt, three, warm, g));
  }
  SECTION("steps 0: never carried") {
    SuperquadricWarmStart warm = p.warm;
    CHECK_FALSE(carry_superquadric_contact(A, B, still_a, still_b, dt, CarryLimits{0, 1.0}, warm, g));
  }
  SECTION("the surfaces' motion adds up to the limit") {
    SuperquadricWarmStart warm = p.warm;
    const double speed = 0.4e-4 * size / dt;  // 0.4e-4 of the grain per step, along the normal's plane
    const Vec3 side = p.g.normal.unitOrthogonal();
    const StepMotion sliding{A.centre, speed * side, Vec3::Zero(), A.bound};
    const CarryLimits limits{10, 1e-4};
    CHECK(carry_superquadric_contact(A, B, sliding, still_b, dt, limits, warm, g));
    CHECK(warm.carried_motion == Approx(0.4e-4 * size).epsilon(1e-6));
    CHECK(carry_superquadric_contact(A, B, sliding, still_b, dt, limits, warm, g));
    CHECK_FALSE(carry_superquadric_contact(A, B, sliding, still_b, dt, limits, warm, g));
    // A relative rotation counts at the grains' mean bounding radius: A turning about the
    // contact point, which stays still.
    SuperquadricWarmStart turning_warm = p.warm;
    const Vec3 omega = (0.4e-4 * size / (0.5 * (A.bound + B.bound) * dt)) * p.g.normal;
    const StepMotion turning{A.centre, -omega.cross(p.g.point - A.centre), omega, A.bound};
    REQUIRE(carry_superquadric_contact(A, B, turning, still_b, dt, limits, turning_warm, g));
    CHECK(turning_warm.carried_motion == Approx(0.4e-4 * size).epsilon(1e-4));
  }
  SECTION("a carried overlap that would not be positive is solved") {
    SuperquadricWarmStart warm = p.warm;
    // A leaving B along the normal by more than the overlap in one step.
    const StepMotion leaving{A.centre, (2.0 * p.g.overlap / dt) * p.g.normal, Vec3::Zero(), A.bound};
    CHECK_FALSE(carry_superquadric_contact(A, B, leaving, still_b, dt, kAlways, warm, g));
    // Pressing in, the overlap grows by the normal speed times dt.
    const StepMotion pressing{A.centre, -(0.1 * p.g.overlap / dt) * p.g.normal, Vec3::Zero(), A.bound};
    REQUIRE(carry_superquadric_contact(A, B, pressing, still_b, dt, kAlways, warm, g));
    CHECK(g.overlap == Approx(1.1 * p.g.overlap).epsilon(1e-6));
    // The next carry starts from the carried overlap.
    REQUIRE(carry_superquadric_contact(A, B, pressing, still_b, dt, kAlways, warm, g));
    CHECK(g.overlap == Approx(1.2 * p.g.overlap).epsilon(1e-6));
  }
  SECTION("a pair apart at the last step is not carried, and a solve that finds it apart keeps nothing") {
    SuperquadricWarmStart warm = p.warm;
    warm.slack = 0.0;  // as a solve that found the pair apart leaves it
    CHECK_FALSE(carry_superquadric_contact(A, B, still_a, still_b, dt, kAlways, warm, g));
    // B drawn back along the normal to a gap of 1e-3 of the grain, the bounding spheres still
    // overlapping: the solve runs and finds the pair apart.
    const SqBody back = body(B.centre - (p.g.overlap + 1e-3 * size) * p.g.normal, p.b.shape.q, p.b.shape.half_axes,
                             p.b.shape.n);
    REQUIRE((back.centre - A.centre).norm() < A.bound + back.bound);
    ContactGeometry apart;
    REQUIRE(superquadric_pair(A, back, warm, apart) == SqResult::Apart);
    CHECK(warm.normal_body.isZero());
    CHECK(warm.slack >= 0.0);  // nothing for a carry to read as an overlap
  }
}
