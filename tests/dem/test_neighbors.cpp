// The cell-list Verlet list against brute force, statically and along a dynamic run (which
// also checks that the list is rebuilt before any touching pair can be missed).
#include <catch2/catch.hpp>
#include <algorithm>
#include <random>
#include <set>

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
  bool ascending = true;
  for (int i = 0; i < n; ++i)
    for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      listed.insert({i, nl.partner[k]});
      ascending = ascending && (k == nl.start[i] || nl.partner[k - 1] < nl.partner[k]);
    }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((x[i] - x[j]).norm() < r[i] + r[j] + skin) brute.insert({i, j});
  CHECK(listed == brute);
  CHECK(ascending);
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
    const auto& p = w.particles();
    std::size_t touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j)
        touching += (p.state.x[i] - p.state.x[j]).norm() < p.props.bound_radius[i] + p.props.bound_radius[j];
    CHECK(w.pair_contacts() == touching);
    checked += touching;
  }
  CHECK(checked > 1000);
}
