// The distance by which the pair loop skips super-quadric solves (superquadric_contact.hpp): the
// bound a midway solve records for a pair found apart must never exceed the true distance
// between the grains (a skipped solve would miss a contact), it must stay below it while the
// grains move and the loop takes separation_loss off every step, and it must not be trivially
// small.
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
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero(), h;
  Quat q;
  double n;
  SqBody body() const { return SqBody(x, q.toRotationMatrix(), h, n, superquadric_bound_radius(h, n), false); }
  StepMotion motion() const { return {x, v, w, superquadric_bound_radius(h, n)}; }
};

Grain random_grain(std::mt19937& rng) {
  const test::PaperGrainShape shape = test::random_paper_shape(rng);
  Grain g;
  g.h = shape.half_axes, g.n = shape.n, g.q = shape.q;
  return g;
}

bool touching(const Grain& a, const Grain& b) {
  SuperquadricWarmStart warm;  // cold: solved to round-off
  ContactGeometry g;
  const SqResult r = superquadric_pair(a.body(), b.body(), warm, g);
  REQUIRE(r != SqResult::Failed);
  return r == SqResult::Touching;
}

// The distance bound is a lower bound iff no translation of B shorter than it makes the grains
// touch: tried towards A's centre and in 24 random directions.
void require_no_contact_within(const Grain& a, const Grain& b, double distance, std::mt19937& rng) {
  const double reach = 0.999 * distance;
  Grain moved = b;
  moved.x = b.x + reach * (a.x - b.x).normalized();
  REQUIRE_FALSE(touching(a, moved));
  for (int k = 0; k < 24; ++k) {
    moved.x = b.x + reach * random_direction(rng);
    REQUIRE_FALSE(touching(a, moved));
  }
}

// The translation of B towards A's centre at which the grains start to touch (bisection).
double approach_to_contact(const Grain& a, const Grain& b) {
  const Vec3 towards = (a.x - b.x).normalized();
  double lo = 0, hi = (a.x - b.x).norm();
  Grain moved = b;
  while (hi - lo > 1e-10) {
    const double mid = 0.5 * (lo + hi);
    moved.x = b.x + mid * towards;
    (touching(a, moved) ? hi : lo) = mid;
  }
  return lo;
}

void rotate(Quat& q, const Vec3& w, double dt) {
  const double angle = w.norm() * dt;
  if (angle > 0) q = (Quat(Eigen::AngleAxisd(angle, w.normalized())) * q).normalized();
}

}  // namespace

TEST_CASE("a super-quadric pair found apart records a lower bound on its distance, not a trivial one", "[superquadric]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int pairs = 0, warm_pairs = 0;
  double worst_ratio = 1.0;
  for (int trial = 0; trial < 800; ++trial) {
    const Grain a = random_grain(rng);
    Grain b = random_grain(rng);
    const double ra = a.body().bound, rb = b.body().bound;
    b.x = (0.55 + 0.45 * u(rng)) * (ra + rb) * random_direction(rng);  // bounding spheres overlap
    SuperquadricWarmStart warm;
    ContactGeometry g;
    if (superquadric_pair(a.body(), b.body(), warm, g) != SqResult::Apart || !warm.valid) continue;
    ++pairs;
    REQUIRE(warm.slack >= 0);
    require_no_contact_within(a, b, warm.slack, rng);
    // Not trivial: the approach along the line of centres bounds the distance from above.
    const double approach = approach_to_contact(a, b);
    REQUIRE(warm.slack <= approach);
    worst_ratio = std::min(worst_ratio, warm.slack / approach);
    // The loop's usual case: the warm solve one step later, after a small move (accepted early).
    b.x += 1e-3 * rb * random_direction(rng);
    b.q = (Quat(Eigen::AngleAxisd(1e-3, random_direction(rng))) * b.q).normalized();
    if (superquadric_pair(a.body(), b.body(), warm, g) == SqResult::Apart) {
      ++warm_pairs;
      require_no_contact_within(a, b, warm.slack, rng);
    }
  }
  INFO("pairs " << pairs << ", warm " << warm_pairs << ", worst bound / approach " << worst_ratio);
  REQUIRE(pairs > 100);
  REQUIRE(warm_pairs > 100);
  CHECK(worst_ratio > 0.8);  // measured 0.92
}

TEST_CASE("the distance bound less the per-step loss stays below the distance of moving grains", "[superquadric]") {
  // Translation dominated, spin dominated (a rotating elongated grain sweeps its tips towards the
  // other) and both; 1e-5 s steps, the grains closing in.
  std::mt19937 rng(5);
  const double dt = 1e-5;
  struct Motion { double speed, spin; };
  for (const Motion m : {Motion{0.5, 0.0}, Motion{0.0, 300.0}, Motion{0.3, 200.0}}) {
    int tracked = 0;
    for (int trial = 0; trial < 40 && tracked < 6; ++trial) {
      Grain a = random_grain(rng), b = random_grain(rng);
      a.h.x() *= 1.6;  // elongated, so that spin closes the gap
      b.x = 0.9 * (a.body().bound + b.body().bound) * random_direction(rng);
      SuperquadricWarmStart warm;
      ContactGeometry g;
      if (superquadric_pair(a.body(), b.body(), warm, g) != SqResult::Apart || warm.slack <= 0) continue;
      ++tracked;
      a.v = m.speed * (b.x - a.x).normalized();
      b.v = -a.v;
      a.w = m.spin * random_direction(rng), b.w = m.spin * random_direction(rng);
      double predicted = warm.slack;
      for (int step = 0; step < 400 && predicted > 0; ++step) {
        a.x += dt * a.v, b.x += dt * b.v;
        rotate(a.q, a.w, dt), rotate(b.q, b.w, dt);
        predicted -= separation_loss(a.motion(), b.motion(), dt);
        if (predicted > 0 && step % 10 == 0) require_no_contact_within(a, b, predicted, rng);
      }
    }
    REQUIRE(tracked == 6);
  }
}

TEST_CASE("grains turning together lose distance only by their relative motion", "[superquadric]") {
  // The fill rolling with its container: both grains orbit an axis 30 mm away at 20 rad/s as one
  // rigid body (positions and orientations turned exactly, velocities those of the step, as
  // the integrator's), plus a small relative drift. Each grain alone sweeps 2 |w| bound dt per
  // step, which would use up a 10 um margin in about a hundred steps.
  std::mt19937 rng(3);
  const double dt = 2.26e-6;  // the paper scene's step
  const Vec3 axis = Vec3::UnitZ(), centre(0.03, 0.0, 0.0);
  const double rate = 20.0;
  const Eigen::AngleAxisd turn(rate * dt, axis);
  int tracked = 0;
  double worst_kept = 1.0;
  for (int trial = 0; trial < 60 && tracked < 8; ++trial) {
    Grain a = random_grain(rng), b = random_grain(rng);
    a.h.x() *= 1.6;
    b.x = 0.9 * (a.body().bound + b.body().bound) * random_direction(rng);
    SuperquadricWarmStart warm;
    ContactGeometry g;
    if (superquadric_pair(a.body(), b.body(), warm, g) != SqResult::Apart || warm.slack <= 1e-5) continue;
    ++tracked;
    const Vec3 drift = 1e-4 * random_direction(rng);  // 0.1 mm/s of b against a
    const double start = warm.slack;
    double predicted = start;
    for (int step = 0; step < 2000 && predicted > 0; ++step) {
      for (Grain* grain : {&a, &b}) {
        const Vec3 before = grain->x;
        grain->x = centre + turn * (grain->x - centre) + (grain == &b ? Vec3(dt * drift) : Vec3::Zero());
        grain->v = (grain->x - before) / dt;
        grain->w = rate * axis;
        grain->q = (Quat(turn) * grain->q).normalized();
      }
      predicted -= separation_loss(a.motion(), b.motion(), dt);
      if (predicted > 0 && step % 100 == 0) require_no_contact_within(a, b, predicted, rng);
    }
    worst_kept = std::min(worst_kept, predicted / start);
  }
  INFO("worst fraction of the bound kept after 2000 steps: " << worst_kept);
  REQUIRE(tracked == 8);
  // 2000 steps of the drift cost 0.45 um of a bound above 10 um; the spins alone, 2 |w| bound dt
  // per grain and step, would have cost 0.2 mm.
  CHECK(worst_kept > 0.9);
}

TEST_CASE("any direction's plane gap bounds the distance from below; the kept plane settles the next steps", "[superquadric]") {
  // plane_gap is exact for every direction (two support points), so a kept plane can never hide
  // a contact, whatever has happened to the grains since it was found.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int apart = 0, settled = 0, touching_later = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Grain a = random_grain(rng);
    Grain b = random_grain(rng);
    const double ra = a.body().bound, rb = b.body().bound;
    b.x = (0.55 + 0.45 * u(rng)) * (ra + rb) * random_direction(rng);
    // Random directions: positive gaps are distances no translation of B undercuts.
    const double gap = plane_gap(a.body(), b.body(), random_direction(rng));
    if (gap > 0) require_no_contact_within(a, b, gap, rng);
    SuperquadricWarmStart warm;
    ContactGeometry g;
    if (superquadric_pair(a.body(), b.body(), warm, g) != SqResult::Apart || !warm.valid) continue;
    ++apart;
    REQUIRE_FALSE(warm.plane_body.isZero());
    // One step's move: the kept plane answers (the midway point is not moved by a solve).
    const Vec3 midway = warm.midway_body;
    b.x += 1e-3 * rb * random_direction(rng);
    b.q = (Quat(Eigen::AngleAxisd(1e-3, random_direction(rng))) * b.q).normalized();
    const SqResult next = superquadric_pair(a.body(), b.body(), warm, g);
    if (next == SqResult::Apart) require_no_contact_within(a, b, warm.slack, rng);
    REQUIRE(next == (touching(a, b) ? SqResult::Touching : SqResult::Apart));
    settled += next == SqResult::Apart && warm.midway_body == midway;
    // Pushed into contact, the pair is found touching despite its kept plane.
    b.x += 1.05 * approach_to_contact(a, b) * (a.x - b.x).normalized();
    if (touching(a, b)) {
      ++touching_later;
      REQUIRE(superquadric_pair(a.body(), b.body(), warm, g) == SqResult::Touching);
      REQUIRE(warm.plane_body.isZero());
    }
  }
  INFO("apart " << apart << ", settled by the kept plane " << settled << ", pushed into contact " << touching_later);
  REQUIRE(apart > 100);
  REQUIRE(touching_later > 100);
  CHECK(settled > 0.8 * apart);
}
