// The drift of grains against the fill's rigid motion (fill_drift.hpp), which lets the pair loop
// skip candidates that are still apart since the list was built.
#include <catch2/catch.hpp>

#include <random>

#include "dem/fill_drift.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

struct Cloud {
  std::vector<Vec3> x, v;
  std::vector<double> m;
};

// 300 grains in a 40 mm ball around (0.3, 0.1, -0.2) m.
Cloud random_cloud(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  while (c.x.size() < 300) {
    const Vec3 r(u(rng), u(rng), u(rng));
    if (r.norm() > 1) continue;
    c.x.push_back(Vec3(0.3, 0.1, -0.2) + 0.04 * r);
    c.m.push_back(1e-6 * (1.5 + u(rng)));
  }
  c.v.assign(c.x.size(), Vec3::Zero());
  return c;
}

// One step of straight drift, x += dt v, with the drift bookkeeping of the pair pass.
void drift_step(Cloud& c, FillDrift& fd, double dt) {
  MassMoments moments;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    c.x[i] += dt * c.v[i];
    fd.add_step(i, c.m[i], 0.0, c.x[i], c.v[i], Vec3::Zero(), dt, &moments);  // points: no lever arm
  }
  fd.finish_step(&moments, dt);
}

// A drum of 400 super-quadrics turning fast (omega^2 R / g = 3 at ten g).
const char* const kFastDrum = R"(
[simulation]
dt_fraction = 0.15
gravity = [0, -100, 0]
[particles]
shape = "superquadric"
count = 400
major_axis_min = 0.8e-3
major_axis_max = 1.6e-3
seed = 4
region_min = [-0.006, -0.006, 0.0]
region_max = [0.006, 0.006, 0.032]
settle_time = 0.0
[[wall]]
type = "cylinder"
origin = [0, 0, 0.016]
axis = [0, 0, 1]
radius = 0.0085
length = 0.032
capped = true
angular_velocity = [0, 0, 60]
)";

}  // namespace

TEST_CASE("the rigid fit recovers a rigid velocity field", "[dem]") {
  std::mt19937 rng(5);
  Cloud c = random_cloud(rng);
  const RigidVelocity truth{Vec3(0.4, -0.2, 0.1), Vec3(3.0, -20.0, 7.0), Vec3(0.31, 0.09, -0.2)};
  MassMoments moments;
  for (std::size_t i = 0; i < c.x.size(); ++i) moments.add(c.m[i], c.x[i], truth.at(c.x[i]));
  const RigidVelocity fit = moments.rigid_fit();
  // The fit's centre is the centre of mass, not truth's: compare the fields, not the centres.
  for (std::size_t i = 0; i < c.x.size(); ++i) CHECK((fit.at(c.x[i]) - truth.at(c.x[i])).norm() < 1e-12);
  CHECK((fit.omega - truth.omega).norm() < 1e-10);

  SECTION("no mass or grains on one line: no turn, and nothing non-finite") {
    CHECK(MassMoments{}.rigid_fit().omega == Vec3::Zero());
    MassMoments line;
    for (int k = 0; k < 5; ++k) line.add(1.0, Vec3(0.01 * k, 0, 0), Vec3(0, 0.1 * k, 0));
    const RigidVelocity r = line.rigid_fit();
    CHECK(r.velocity.allFinite());
    CHECK(r.omega == Vec3::Zero());
  }
}

TEST_CASE("a fill turning and translating rigidly drifts only by the turn's second-order term", "[dem]") {
  // Each step the grains take the rigid field at their positions, turning about their centre of
  // mass, and drift straight: against the fitted field, which must be carried with the fill from
  // step to step, they move only by the straight drift's departure from the exact turn,
  // (|omega| dt)^2 / 2 |x - X| a step. (Turning about another point, the centre of mass itself
  // accelerates, and the field fitted to the step before lags by that acceleration times dt.)
  std::mt19937 rng(7);
  Cloud c = random_cloud(rng);
  FillDrift fd;
  fd.restart(c.x.size());
  const Vec3 V(0.8, -0.3, 0.0), omega(0.0, 0.0, 25.0);
  Vec3 centre = Vec3::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i) centre += c.m[i] * c.x[i], mass += c.m[i];
  centre /= mass;
  const double dt = 2e-6;
  double lab = 0;
  std::vector<double> expected(c.x.size(), 0.0);
  const double turn = omega.norm() * dt;
  for (int step = 0; step < 1000; ++step) {
    for (std::size_t i = 0; i < c.x.size(); ++i) c.v[i] = V + omega.cross(c.x[i] - centre);
    if (step > 0)  // the first step after a restart is not counted
      for (std::size_t i = 0; i < c.x.size(); ++i) expected[i] += 0.5 * turn * turn * (c.x[i] - centre).norm();
    centre += dt * V;
    lab += (V.norm() + omega.norm() * 0.04) * dt;
    drift_step(c, fd, dt);
  }
  double worst = 0, allowed = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    worst = std::max(worst, fd.drift(i) - expected[i]);
    allowed = std::max(allowed, expected[i]);
  }
  INFO("largest drift beyond the turn's term " << worst << " m (that term up to " << allowed
                                               << " m); lab-frame motion up to " << lab << " m");
  CHECK(lab > 1e-3);
  // Round-off only (the update's own allowance is 4e-16 |x| a step): measuring the velocity
  // against the field at the step's end instead of its start would add 1.3e-7 m, and leaving the
  // field's centre where it was fitted 8.5e-8 m.
  CHECK(std::abs(worst) < 1e-12);
  CHECK(allowed < 6e-8);
}

TEST_CASE("no pair closes its distance by more than its two grains' drifts", "[dem]") {
  // A turning fill whose grains also move against it, each with its own velocity plus noise
  // drawn every step: every pair's distance stays above its distance at the start less the two
  // drifts.
  std::mt19937 rng(11);
  std::normal_distribution<double> jiggle(0.0, 0.005), own(0.0, 0.05);
  Cloud c = random_cloud(rng);
  std::vector<Vec3> against(c.x.size());
  for (Vec3& u : against) u = Vec3(own(rng), own(rng), own(rng));
  FillDrift fd;
  fd.restart(c.x.size());
  // As in the world, where the list is built after a step's drift, the first step after a
  // restart is not counted: the drifts start from the positions after it.
  std::vector<Vec3> start;
  const Vec3 omega(5.0, 0.0, 20.0);
  const double dt = 2e-6;
  double tightest = 0, worst_excess = -1;
  for (int step = 0; step < 400; ++step) {
    Vec3 centre = Vec3::Zero();
    for (const Vec3& x : c.x) centre += x / static_cast<double>(c.x.size());
    for (std::size_t i = 0; i < c.x.size(); ++i)
      c.v[i] = Vec3(0.5, 0, 0) + omega.cross(c.x[i] - centre) + against[i] + Vec3(jiggle(rng), jiggle(rng), jiggle(rng));
    drift_step(c, fd, dt);
    if (step == 0) start = c.x;
    if (step % 50 != 49) continue;
    for (std::size_t i = 0; i < c.x.size(); ++i)
      for (std::size_t j = i + 1; j < c.x.size(); ++j) {
        const double closed = (start[i] - start[j]).norm() - (c.x[i] - c.x[j]).norm();
        const double bound = fd.drift(i) + fd.drift(j);
        worst_excess = std::max(worst_excess, closed - bound);
        tightest = std::max(tightest, closed / bound);
      }
  }
  INFO("largest closing over its bound " << tightest << "; largest excess " << worst_excess << " m");
  CHECK(worst_excess < 0);
  CHECK(tightest > 0.5);  // the bound is not vacuous: some pairs close by more than half of it
}

TEST_CASE("pairs skipped as known apart are apart, and skipping keeps the flow", "[dem]") {
  // A drum of super-quadrics turning fast: the bed is carried round, so most candidates are
  // skipped. Every step, every pair skipped or just found apart is checked by an exact solve.
  // The flow against a run that screens every candidate every step: the same within the
  // spread of a chaotic flow (the runs differ at the solver's tolerance from the first pair
  // that is solved at another step).
  Scene a = test::scene_from(kFastDrum), b = test::scene_from(kFastDrum);
  a.world->set_verify_skips(true);
  b.world->set_skip_far_pairs(false);
  const std::int64_t skipped_before = b.world->profile().pairs_skipped;  // at the initial forces
  test::run_for(*a.world, 0.03);
  test::run_for(*b.world, 0.03);
  const Profile& p = a.world->profile();
  const double skipped = static_cast<double>(p.pairs_skipped) / static_cast<double>(p.pair_candidates);
  INFO("skipped " << skipped << " of " << p.pair_candidates << " candidates; rebuilds " << p.rebuilds);
  CHECK(p.skips_wrong == 0);
  CHECK(skipped > 0.5);
  CHECK(b.world->profile().pairs_skipped == skipped_before);
  const double da = a.world->energy().dissipated_total(), db = b.world->energy().dissipated_total();
  INFO("dissipated " << da << " J skipping, " << db << " J screening all; contacts " << a.world->pair_contacts()
                     << " against " << b.world->pair_contacts());
  CHECK(std::abs(da - db) < 0.01 * db);
  INFO("ledger residual " << a.world->balance_error() << " skipping, " << b.world->balance_error() << " screening all");
  CHECK(std::abs(a.world->balance_error() - b.world->balance_error()) < 1e-3);  // the scene's own ~0.5 %
  CHECK(a.world->pair_contacts() > 100);
}

TEST_CASE("the skip margins and drifts are restored from a checkpoint", "[dem]") {
  // A world restored from another's saved state skips the same candidates from the first step
  // on and stays the same in every bit.
  Scene a = test::scene_from(kFastDrum), b = test::scene_from(kFastDrum);
  test::run_for(*a.world, 0.01);
  restart::StateArchive saved;
  a.world->save_state(saved);
  b.world->restore_state(saved);
  const std::int64_t skipped_a = a.world->profile().pairs_skipped, skipped_b = b.world->profile().pairs_skipped;
  for (int step = 0; step < 300; ++step) a.world->step(), b.world->step();
  const std::int64_t more_a = a.world->profile().pairs_skipped - skipped_a;
  CHECK(more_a > 0);
  CHECK(b.world->profile().pairs_skipped - skipped_b == more_a);
  const auto& pa = a.world->particles();
  const auto& pb = b.world->particles();
  REQUIRE(pa.size() == pb.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) same += pa.state.x[i] == pb.state.x[i] && pa.state.v[i] == pb.state.v[i];
  CHECK(same == pa.size());
}
