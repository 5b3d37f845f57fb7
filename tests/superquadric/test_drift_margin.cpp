// A super-quadric pair known apart by a margin stays apart while its grains' drifts against the
// fill's rigid motion (fill_drift.hpp) add up to less: the rule by which the pair loop skips
// candidates unread. The grains ride a fill turning with its container and also move and spin
// against it, including the elongated grains whose spin sweeps their tips towards each other.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dem/fill_drift.hpp"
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
  double bound() const { return superquadric_bound_radius(h, n); }
  SqBody body() const { return SqBody(x, q.toRotationMatrix(), h, n, bound(), false); }
};

bool touching(const Grain& a, const Grain& b) {
  SuperquadricWarmStart warm;  // cold: solved to round-off
  ContactGeometry g;
  const SqResult r = superquadric_pair(a.body(), b.body(), warm, g);
  REQUIRE(r != SqResult::Failed);
  return r == SqResult::Touching;
}

// The margin is a lower bound on the distance iff no translation of B shorter than it makes the
// grains touch: tried towards A's centre and in 24 random directions.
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

}  // namespace

TEST_CASE("a super-quadric pair known apart stays apart while its drifts stay below the margin", "[superquadric]") {
  // The fill: 200 point masses in a 20 mm ball orbiting an axis 30 mm away at 20 rad/s; the pair
  // rides it 10 mm from the axis. Against the fill the pair drifts at `speed` and spins at
  // `spin`; the margin is the distance bound of a cold solve.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 2.26e-6;  // the paper scene's step
  const Vec3 axis = Vec3::UnitZ(), centre(0.03, 0.0, 0.0);
  const double rate = 20.0;
  const Eigen::AngleAxisd turn(rate * dt, axis);
  std::vector<Vec3> fill;
  while (fill.size() < 200) {
    const Vec3 r(u(rng), u(rng), u(rng));
    if (r.norm() <= 1) fill.push_back(centre + 0.02 * r);
  }
  struct Motion { double speed, spin; };
  double kept_at_rest = 1.0;
  for (const Motion m : {Motion{0.0, 0.0}, Motion{0.5, 0.0}, Motion{0.0, 300.0}, Motion{0.3, 200.0}}) {
    int tracked = 0;
    for (int trial = 0; trial < 60 && tracked < 5; ++trial) {
      Grain a, b;
      for (Grain* g : {&a, &b}) {
        const test::PaperGrainShape shape = test::random_paper_shape(rng);
        g->h = shape.half_axes, g->n = shape.n, g->q = shape.q;
      }
      a.h.x() *= 1.6;  // elongated, so that spin closes the gap
      a.x = centre + Vec3(0.01, 0, 0);
      b.x = a.x + 0.9 * (a.bound() + b.bound()) * random_direction(rng);
      SuperquadricWarmStart warm;
      ContactGeometry g;
      if (superquadric_pair(a.body(), b.body(), warm, g) != SqResult::Apart || warm.slack <= 1e-6) continue;
      ++tracked;
      const double margin = warm.slack;
      // Against the fill: b closes on a, and each spins about its own random axis.
      const Vec3 closing = m.speed * (a.x - b.x).normalized();
      const Vec3 spin_a = m.spin * random_direction(rng), spin_b = m.spin * random_direction(rng);
      // The drifts start from zero at the known-apart positions; as in the world, the step that
      // ended there is not counted but gives the first rigid map (its velocities: the fill's).
      FillDrift fd;
      fd.restart(fill.size() + 2);
      MassMoments first;
      for (std::size_t i = 0; i < fill.size(); ++i)
        fd.add_step(i, 1e-6, 0.0, fill[i], (centre + turn * (fill[i] - centre) - fill[i]) / dt, rate * axis, dt, &first);
      fd.finish_step(&first, dt);
      double left = margin;
      for (int step = 0; step < 2000 && left > 0; ++step) {
        MassMoments moments;
        for (std::size_t i = 0; i < fill.size(); ++i) {
          const Vec3 before = fill[i];
          fill[i] = centre + turn * (fill[i] - centre);
          fd.add_step(i, 1e-6, 0.0, fill[i], (fill[i] - before) / dt, rate * axis, dt, &moments);
        }
        int index = static_cast<int>(fill.size());
        for (Grain* grain : {&a, &b}) {
          const Vec3 before = grain->x;
          const Vec3 spin = grain == &a ? spin_a : spin_b;
          grain->x = centre + turn * (grain->x - centre) + (grain == &b ? Vec3(dt * closing) : Vec3::Zero());
          const double angle = spin.norm() * dt;
          const Quat own = angle > 0 ? Quat(Eigen::AngleAxisd(angle, spin.normalized())) : Quat::Identity();
          grain->q = (Quat(turn) * own * grain->q).normalized();
          fd.add_step(index++, 1e-6, grain->bound(), grain->x, (grain->x - before) / dt, rate * axis + spin, dt,
                      &moments);
        }
        fd.finish_step(&moments, dt);
        left = margin - fd.drift(fill.size()) - fd.drift(fill.size() + 1);
        if (left > 0 && step % 100 == 0) require_no_contact_within(a, b, left, rng);
      }
      if (m.speed == 0 && m.spin == 0) kept_at_rest = std::min(kept_at_rest, left / margin);
    }
    REQUIRE(tracked == 5);
  }
  // Riding the fill without moving against it, a pair keeps its margin: 2000 steps cost only the
  // turns' second-order terms. Each grain alone sweeps 2 |w| bound dt per step in the lab.
  INFO("least fraction of the margin kept after 2000 steps at rest in the fill: " << kept_at_rest);
  CHECK(kept_at_rest > 0.9);
}
