// The settled sample behind check's forecast (src/run/settled_sample.hpp): a sample of the
// scene's grains settled in a box is a packed bed, and its tiles hold its contacts, at rest,
// with none between copies.
#include <catch2/catch.hpp>
#include <algorithm>
#include <sstream>

#include "run/run_scene.hpp"
#include "run/settled_sample.hpp"

using namespace drumroll;

namespace {
const std::string kQuick = DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_quick.toml";
}

TEST_CASE("a settled sample is a packed bed, and its tiles keep its contacts in place", "[run]") {
  const Scenario s = load_scenario(kQuick, {{"particles.count", "1500"}, {"particles.settle_time", "0.15"}});
  std::ostringstream log;
  RunScene rs = prepare_scene(s, {nullptr, false, {}}, log);
  const dem::World& world = *rs.scene.world;
  const SettledSample sample = settle_sample(world, s, 500);
  REQUIRE(sample.tiles);
  CHECK(sample.grains == 500);
  CHECK(sample.settle_time >= 0.05);
  CHECK(sample.settle_time <= 0.3 + 1e-9);
  // Frictional spheres at rest touch 3 to 8 others each (walls counted as grains): a pile of
  // columns, one grain on another, would touch 2.
  CHECK(sample.pairs_per_grain_bed > 1.5);
  CHECK(sample.pairs_per_grain_bed < 4.0);
  // Three whole copies: their pairs are the sample's own, its walls gone, and none across copies.
  const dem::World& tiles = *sample.tiles;
  REQUIRE(tiles.particles().size() == 1500);
  CHECK(sample.pairs_per_grain_tiles > 0.5 * sample.pairs_per_grain_bed);
  CHECK(sample.pairs_per_grain_tiles < sample.pairs_per_grain_bed);
  CHECK(static_cast<double>(bounding_overlaps(tiles)) == Approx(1500 * sample.pairs_per_grain_tiles));
  // Held in place: a hundred steps of their contact forces move no grain by a nanometre.
  dem::World& moving = *sample.tiles;
  const std::vector<Vec3> before = moving.particles().state.x;
  const std::vector<std::int64_t> ids = moving.particles().props.id;
  for (int k = 0; k < 100; ++k) moving.step();
  double moved = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    // a rebuild may reorder the grains: compare by id
    const auto j = static_cast<std::size_t>(std::find(moving.particles().props.id.begin(), moving.particles().props.id.end(), ids[i]) -
                                            moving.particles().props.id.begin());
    moved = std::max(moved, (moving.particles().state.x[j] - before[i]).norm());
  }
  CHECK(moved < 1e-9);
  // The same grains held apart have no pair even within the neighbour skin.
  const auto apart = grains_apart(world);
  CHECK(apart->neighbors().entries() == 0);
}
