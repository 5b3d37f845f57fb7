// The eight-lane warm solve of super-quadric pairs (superquadric_pair_lanes.hpp) against the scalar
// superquadric_pair, on random pairs of the paper's grains one step after a solve: the same
// answer, geometry and warm start to round-off where a lane's step is accepted, and the scalar
// answer exactly where it is not.
#include <catch2/catch.hpp>
#include <random>

#include "dem/superquadric_geometry.hpp"
#include "dem/superquadric_pair_lanes.hpp"
#include "paper_grains.hpp"

using namespace drumroll;
using namespace drumroll::dem;
using namespace drumroll::test;

namespace {

SqBody body(const Vec3& c, const Quat& q, const Vec3& h, double n) {
  return SqBody(c, q.toRotationMatrix(), h, n, superquadric_bound_radius(h, n), false);
}

Quat small_turn(std::mt19937& rng, double angle) {
  return Quat(Eigen::AngleAxisd(angle, random_direction(rng)));
}

// A pair of random paper grains at a random distance, solved once from cold (the previous step),
// then moved by `motion` of the grain size and turned by as many radians: the pair to solve now.
struct SteppedPair {
  SqBody a, b;
  SuperquadricWarmStart warm;
};
SteppedPair stepped_pair(std::mt19937& rng, double motion) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const PaperGrainShape sa = random_paper_shape(rng), sb = random_paper_shape(rng);
  const double reach = superquadric_bound_radius(sa.half_axes, sa.n) + superquadric_bound_radius(sb.half_axes, sb.n);
  const Vec3 cb = random_direction(rng) * reach * (0.55 + 0.4 * u(rng));
  SteppedPair p{body(Vec3::Zero(), sa.q, sa.half_axes, sa.n), body(cb, sb.q, sb.half_axes, sb.n), {}};
  ContactGeometry g;
  superquadric_pair(p.a, p.b, p.warm, g);
  const double size = std::min(p.a.bound, p.b.bound);
  p.a = body(motion * size * random_direction(rng), small_turn(rng, motion) * sa.q, sa.half_axes, sa.n);
  p.b = body(cb + motion * size * random_direction(rng), small_turn(rng, motion) * sb.q, sb.half_axes, sb.n);
  return p;
}

struct Solved {
  SqResult result;
  ContactGeometry g;
  SuperquadricWarmStart warm;
};

Solved scalar(const SteppedPair& p) {
  Solved s{SqResult::Apart, {}, p.warm};
  s.result = superquadric_pair(p.a, p.b, s.warm, s.g);
  return s;
}

// The pairs through screening, the lane solve of the Warm ones, and the scalar solve of the rest.
std::vector<Solved> in_lanes(const std::vector<SteppedPair>& pairs) {
  std::vector<Solved> out(pairs.size());
  std::vector<SqBody> bodies;
  std::vector<SqWarmJob> jobs;
  std::vector<std::size_t> job_pair;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    out[k].warm = pairs[k].warm;
    bodies.push_back(pairs[k].a), bodies.push_back(pairs[k].b);
    Vec3 x = Vec3::Zero();
    double lambda = 1.0;
    const SqScreen screen = screen_superquadric_pair(pairs[k].a, pairs[k].b, out[k].warm, x, lambda);
    if (screen == SqScreen::Warm) {
      jobs.push_back({static_cast<std::int32_t>(2 * k), static_cast<std::int32_t>(2 * k + 1), &out[k].warm, x, lambda});
      job_pair.push_back(k);
    } else {
      out[k].result = screen == SqScreen::Apart
                          ? SqResult::Apart
                          : solve_superquadric_pair(pairs[k].a, pairs[k].b, out[k].warm, screen, x, lambda, out[k].g);
    }
  }
  std::vector<SqResult> results;
  std::vector<ContactGeometry> geometry;
  solve_warm_superquadric_pairs(bodies, jobs, results, geometry);
  for (std::size_t m = 0; m < jobs.size(); ++m) out[job_pair[m]].result = results[m], out[job_pair[m]].g = geometry[m];
  return out;
}

// What fraction of the pairs screened Warm the lanes accept (the rest go to the scalar path).
double accepted_in_lanes(const std::vector<SteppedPair>& pairs) {
  SqMidwayLanes lanes;
  int accepted = 0, loaded = 0, stepped = 0;
  for (const SteppedPair& p : pairs) {
    SuperquadricWarmStart warm = p.warm;
    Vec3 x;
    double lambda;
    if (screen_superquadric_pair(p.a, p.b, warm, x, lambda) != SqScreen::Warm) continue;
    load_midway_lane(lanes, loaded++, p.a, p.b, x, lambda);
    if (loaded == kSqPairLanes) {
      midway_step_lanes(lanes);
      for (int l = 0; l < kSqPairLanes; ++l) accepted += lanes.accepted[l] != 0;
      loaded = 0, stepped += kSqPairLanes;
    }
  }
  REQUIRE(stepped > 0);
  return static_cast<double>(accepted) / stepped;
}

}  // namespace

TEST_CASE("Super-quadric pairs solved in lanes match the scalar solve", "[superquadric]") {
  std::mt19937 rng(20261217);
  SECTION("one step after a solve: the lanes take most pairs, to round-off") {
    std::vector<SteppedPair> pairs;
    for (int k = 0; k < 4000; ++k) pairs.push_back(stepped_pair(rng, 2e-4));
    const std::vector<Solved> lanes = in_lanes(pairs);
    int touching = 0, planes = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Solved ref = scalar(pairs[k]);
      const Solved& got = lanes[k];
      const double size = std::min(pairs[k].a.bound, pairs[k].b.bound);
      REQUIRE(got.result == ref.result);
      if (ref.result == SqResult::Touching) {
        ++touching;
        // A wrong Hessian or border in the lanes still converges, to a point off by about the
        // step (up to 1e-3 of the grain): tolerances far below that.
        CHECK((got.g.normal - ref.g.normal).norm() < 1e-9);
        CHECK(std::abs(got.g.overlap - ref.g.overlap) < 1e-11 * size);
        CHECK((got.g.point - ref.g.point).norm() < 1e-11 * size);
      }
      if (ref.result == SqResult::Apart && !ref.warm.plane_body.isZero()) {
        ++planes;
        CHECK((got.warm.plane_body - ref.warm.plane_body).norm() < 1e-6f);
        CHECK(std::abs(got.warm.slack - ref.warm.slack) < 1e-11 * size);
      }
      CHECK(got.warm.valid == ref.warm.valid);
      CHECK((got.warm.midway_body - ref.warm.midway_body).norm() < 1e-11 * size);
      CHECK(got.warm.lambda == Approx(ref.warm.lambda).epsilon(1e-9));
    }
    CHECK(touching > 500);
    CHECK(planes > 100);
    // Most warm starts are accepted after one step (85 % at this motion; in the paper scene
    // right after release 99.9 %), so the comparison above is mostly of the lanes' own answers.
    CHECK(accepted_in_lanes(pairs) > 0.75);
  }
  SECTION("warm starts too far off for one step go to the scalar path") {
    std::vector<SteppedPair> pairs;
    for (int k = 0; k < 800; ++k) pairs.push_back(stepped_pair(rng, 0.1));
    CHECK(accepted_in_lanes(pairs) < 0.05);
    const std::vector<Solved> lanes = in_lanes(pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Solved ref = scalar(pairs[k]);
      // Any lane accepted here is held to round-off; the rest must be the scalar solve itself.
      REQUIRE(lanes[k].result == ref.result);
      if (ref.result == SqResult::Touching)
        CHECK(std::abs(lanes[k].g.overlap - ref.g.overlap) < 1e-11 * std::min(pairs[k].a.bound, pairs[k].b.bound));
    }
  }
}
