// The cell-list Verlet list against brute force, statically and along a dynamic run (which
// also checks that the list is rebuilt before any touching pair can be missed).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include "dem/best_fit_rotation.hpp"
#include "dem/cell_grid.hpp"
#include "dem/neighbor_list.hpp"
#include "scenario/random.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
using namespace drumroll::dem;

namespace {

// The list of (x, r) against brute force: the same pairs, each grain's partners ascending (the
// pair lookup bisects them), every partner in its owner's slab or the next.
void check_against_brute_force(const std::vector<Vec3>& x, const std::vector<double>& r, double skin) {
  const int n = static_cast<int>(x.size());
  NeighborList nl;
  nl.build(x, r, skin);
  std::set<std::pair<int, int>> listed, brute;
  bool ascending = true, owned = nl.owner.size() == nl.partner.size();
  for (int i = 0; i < n; ++i)
    for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      listed.insert({i, nl.partner[k]});
      ascending = ascending && (k == nl.start[i] || nl.partner[k - 1] < nl.partner[k]);
      owned = owned && nl.owner[k] == i;
    }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((x[i] - x[j]).norm() < r[i] + r[j] + skin) brute.insert({i, j});
  CHECK(listed == brute);
  CHECK(ascending);
  CHECK(owned);  // each entry names the grain whose partner it is
  // Every pair's partner lies in its owner's slab or the next (what the parallel pair loop needs).
  std::vector<int> slab_of(n);
  for (std::size_t s = 0; s + 1 < nl.slab_start.size(); ++s)
    for (int i = nl.slab_start[s]; i < nl.slab_start[s + 1]; ++i) slab_of[i] = static_cast<int>(s);
  CHECK(nl.slab_start.size() > 4);
  bool adjacent = true;
  for (int i = 0; i < n; ++i)
    for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const int d = slab_of[nl.partner[k]] - slab_of[i];
      adjacent = adjacent && (d == 0 || d == 1);
    }
  CHECK(adjacent);
}

// Pairs whose bounding spheres overlap, brute force.
std::size_t touching_pairs(const World& w) {
  const auto& p = w.particles();
  std::size_t touching = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      touching += (p.state.x[i] - p.state.x[j]).norm() < p.props.bound_radius[i] + p.props.bound_radius[j];
  return touching;
}

}  // namespace

TEST_CASE("the neighbour list finds exactly the pairs brute force finds", "[dem]") {
  Random rng(5);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 3000; ++i) {
    x.emplace_back(rng.uniform(0, 0.02), rng.uniform(0, 0.02), rng.uniform(0, 0.01));
    r.push_back(rng.uniform(0.2e-3, 1.0e-3));  // 1:5 polydisperse
  }
  const double skin = 0.1e-3;
  CellGrid g;
  const double rmax = *std::max_element(r.begin(), r.end());
  g.build(x, 2.0 * rmax + skin, std::max<std::size_t>(8 * x.size(), 4096));
  // The list wants particles sorted at least by layer; World keeps them sorted by cell, where
  // the partners come out in order and the scan of each row starts past i.
  std::vector<std::int32_t> order = g.sorted();
  SECTION("sorted by cell") {}
  SECTION("sorted by layer only, in random order within each layer") {
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return g.layer(g.coords_of(x[a])) < g.layer(g.coords_of(x[b]));
    });
  }
  std::vector<Vec3> xs;
  std::vector<double> rs;
  for (std::int32_t i : order) xs.push_back(x[i]), rs.push_back(r[i]);
  check_against_brute_force(xs, rs, skin);
}

TEST_CASE("a list built on the grid its grains were sorted by is the list built from scratch", "[dem]") {
  // World sorts the grains by a cell grid and hands the list that grid: the list must take the
  // same pairs and the same slabs from its cell counts as from locating every grain.
  Random rng(11);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 3000; ++i) {
    // A gap across the longest axis leaves empty layers between two clusters.
    const double along = i % 2 == 0 ? rng.uniform(0, 0.015) : rng.uniform(0.025, 0.04);
    x.emplace_back(along, rng.uniform(0, 0.01), rng.uniform(0, 0.008));
    r.push_back(rng.uniform(0.2e-3, 0.6e-3));
  }
  const double skin = 0.1e-3;
  const double rmax = *std::max_element(r.begin(), r.end());
  CellGrid g;
  g.build(x, 2.0 * rmax + skin, std::max<std::size_t>(8 * x.size(), 4096));
  std::vector<Vec3> xs;
  std::vector<double> rs;
  for (std::int32_t i : g.sorted()) xs.push_back(x[i]), rs.push_back(r[i]);
  NeighborList scratch, on_grid;
  scratch.build(xs, rs, skin);
  on_grid.build(xs, rs, skin, &g);
  CHECK(on_grid.slab_start.size() > 4);
  CHECK(on_grid.slab_start == scratch.slab_start);
  CHECK(on_grid.start == scratch.start);
  CHECK(on_grid.partner == scratch.partner);
  CHECK(on_grid.owner == scratch.owner);
}

TEST_CASE("a list read back indexes its owners as built, and a broken index is refused", "[dem]") {
  Random rng(7);
  std::vector<Vec3> x;
  for (int i = 0; i < 400; ++i) x.emplace_back(rng.uniform(0, 0.01), rng.uniform(0, 0.01), rng.uniform(0, 0.01));
  CellGrid g;
  g.build(x, 2 * 0.6e-3 + 0.2e-3, 4096);  // the grid the list builds, so that its slabs follow the order
  std::vector<Vec3> xs;
  for (std::int32_t i : g.sorted()) xs.push_back(x[i]);
  const std::vector<double> r(xs.size(), 0.6e-3);
  NeighborList built;
  built.build(xs, r, 0.2e-3);
  REQUIRE(built.entries() > 100);
  NeighborList read;
  read.restore(built.start, built.partner, built.slab_start, xs);
  CHECK(read.owner == built.owner);
  auto short_start = built.start;
  short_start.back() -= 1;  // one entry fewer than the partners
  CHECK_THROWS_AS(read.restore(short_start, built.partner, built.slab_start, xs), std::invalid_argument);
  auto far_partner = built.partner;
  far_partner[3] = static_cast<std::int32_t>(xs.size());  // a grain that does not exist
  CHECK_THROWS_AS(read.restore(built.start, far_partner, built.slab_start, xs), std::invalid_argument);
  auto falling = built.start;
  std::swap(falling[10], falling[200]);
  CHECK_THROWS_AS(read.restore(falling, built.partner, built.slab_start, xs), std::invalid_argument);
}

TEST_CASE("no touching pair is ever missing from the list during a run", "[dem]") {
  Scene scene = test::scene_from(R"(
[simulation]
dt_fraction = 0.1
[particles]
count = 600
radius_min = 0.4e-3
radius_max = 0.8e-3
region_min = [-0.006, 0.0, -0.006]
region_max = [0.006, 0.03, 0.006]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
)");
  World& w = *scene.world;
  std::size_t checked = 0;
  for (int k = 0; k < 30000; ++k) {
    w.step();
    if (k % 500 != 0) continue;
    const std::size_t touching = touching_pairs(w);
    CHECK(w.pair_contacts() == touching);
    checked += touching;
  }
  CHECK(checked > 1000);
}

TEST_CASE("the best-fit rotation recovers a rigid turn, also through a large angle", "[dem]") {
  Random rng(11);
  std::vector<Vec3> a, b;
  const Mat3 Q = Eigen::AngleAxisd(2.5, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 shift(0.3, -0.1, 0.2);
  for (int i = 0; i < 5000; ++i) {
    a.emplace_back(rng.uniform(0.1, 0.14), rng.uniform(-0.02, 0.02), rng.uniform(0, 0.2));
    b.push_back(Q * a.back() + shift);
  }
  const Mat3 R = best_fit_rotation(a, b);
  CHECK((R - Q).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(std::abs(R.determinant() - 1.0) < 1e-12);
  // A mirrored set still gets a proper rotation.
  for (Vec3& p : b) p.z() = -p.z();
  const Mat3 M = best_fit_rotation(a, b);
  CHECK(std::abs(M.determinant() - 1.0) < 1e-12);
  CHECK((M.transpose() * M - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("the list's closing bound ignores a rigid motion of the fill and bounds every pair's closing", "[dem]") {
  Random rng(7);
  std::vector<Vec3> scattered;
  for (int i = 0; i < 1500; ++i) scattered.emplace_back(rng.uniform(0, 0.02), rng.uniform(0, 0.02), rng.uniform(0, 0.01));
  const std::vector<double> r(scattered.size(), 0.5e-3);
  CellGrid g;
  g.build(scattered, 1.2e-3, 4096);
  std::vector<Vec3> x0;  // in cell order, as the list wants them
  for (std::int32_t i : g.sorted()) x0.push_back(scattered[i]);
  NeighborList nl;
  nl.build(x0, r, 0.2e-3);
  // The fill turned by 0.7 rad and carried 5 cm: in the lab frame every grain moved centimetres.
  const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  const Vec3 shift(0.05, 0.01, -0.02);
  std::vector<Vec3> x;
  for (const Vec3& p : x0) x.push_back(Q * p + shift);
  CHECK(nl.closing_bound(x) < 1e-12);

  // How much pair (i, j) has closed its gap, brute force.
  auto largest_closing = [&](const std::vector<Vec3>& now) {
    double worst = 0;
    for (std::size_t i = 0; i < now.size(); ++i)
      for (std::size_t j = i + 1; j < now.size(); ++j)
        worst = std::max(worst, (x0[i] - x0[j]).norm() - (now[i] - now[j]).norm());
    return worst;
  };
  SECTION("each grain also jiggles by up to 20 um") {
    for (Vec3& p : x) p += Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 20e-6;
    const double bound = nl.closing_bound(x);
    CHECK(bound >= largest_closing(x));
    CHECK(bound < 2.0 * std::sqrt(3.0) * 20e-6 * 1.01);
  }
  SECTION("one grain moves 0.1 mm towards a neighbour, the others turn rigidly") {
    const int k = 700;
    int nearest = k == 0 ? 1 : 0;
    for (int j = 0; j < 1500; ++j)
      if (j != k && (x0[j] - x0[k]).norm() < (x0[nearest] - x0[k]).norm()) nearest = j;
    x[k] += Q * (x0[nearest] - x0[k]).normalized() * 0.1e-3;
    const double bound = nl.closing_bound(x);
    CHECK(bound >= largest_closing(x));
    CHECK(largest_closing(x) > 0.099e-3);
    // The two largest displacements added, not twice the largest: about the one grain's move.
    CHECK(bound < 0.1e-3 * 1.05);
  }
  SECTION("non-finite positions make the list stale") {
    x[3].x() = std::nan("");
    CHECK(nl.closing_bound(x) > 1.0);
  }
}

TEST_CASE("a fill turning with its drum keeps its list, and no touching pair is missed", "[dem]") {
  // omega^2 R / g = 10: the grains end pressed to the wall, the fill turning at about 49 rad/s
  // with the wall at 51 (a few grains always fly across).
  Scene scene = test::scene_from(R"(
[simulation]
dt_fraction = 0.2
[particles]
count = 3000
radius = 0.6e-3
region_min = [-0.024, -0.024, -0.006]
region_max = [0.024, 0.024, 0.006]
settle_time = 0.0
[[wall]]
type = "cylinder"
axis = [0, 0, 1]
radius = 0.0375
length = 0.014
angular_velocity = [0, 0, 51.1]
)");
  World& w = *scene.world;
  std::int64_t rebuilds_at_spun = 0;
  double t_spun = 0;
  for (int k = 0; w.time() < 0.4; ++k) {
    w.step();
    if (t_spun == 0 && w.time() >= 0.25) rebuilds_at_spun = w.profile().rebuilds, t_spun = w.time();
    if (k % 5000 == 0) CHECK(w.pair_contacts() == touching_pairs(w));
  }
  const double turned = 51.1 * (w.time() - t_spun);  // rad, about 7.7
  // Measured in the lab frame, grains on the ring (r ~ 37 mm) use up the skin every
  // skin / (2 r omega dt) steps: about 2360 rebuilds over this stretch. After the fill's
  // best-fit rotation only the grains' own motion counts: 1795 rebuilds here, 2366 with the
  // bound taken in the lab frame alone.
  const double skin = 0.4 * 0.6e-3;
  const double lab_frame_rebuilds = turned * 0.037 / (0.5 * skin);
  CHECK(w.profile().rebuilds - rebuilds_at_spun < 0.85 * lab_frame_rebuilds);
  CHECK(touching_pairs(w) > 100);
}
