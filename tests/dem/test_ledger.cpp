// The energy ledger closes: E_kin + E_pot + E_elastic + E_dissipated - W_walls = E_0.
#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace drumroll;

namespace {
const char* kPour = R"(
[simulation]
dt_fraction = 0.05
t_end = 0.2
[contact]
k_n = 600.0
restitution = 0.75
friction = 0.7
[particles]
count = 2000
radius_min = 0.5e-3
radius_max = 0.7e-3
seed = 3
region_min = [-0.008, 0.0, -0.008]
region_max = [0.008, 0.03, 0.008]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.02, 0]
axis = [0, 1, 0]
radius = 0.0115
length = 0.04
capped = false
)";
}  // namespace

TEST_CASE("the energy ledger closes within 1 % over a pour and settle", "[dem]") {
  Scene scene = test::scene_from(kPour);
  dem::World& w = *scene.world;
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    test::run_for(w, 0.01);
    worst = std::max(worst, std::abs(w.balance_error()));
  }
  const dem::EnergyTotals e = w.energy();
  INFO("E0 " << w.initial_energy() << " J, dissipated " << e.dissipated_total() << " J, kinetic " << e.kinetic());
  CHECK(e.dissipated_total() > 0.5 * w.initial_energy());  // the bed really fell and settled
  CHECK(e.kinetic() < 0.05 * w.initial_energy());
  CHECK(worst < 0.01);
  // Every channel is non-negative except by round-off.
  for (int c = 0; c < dem::kDissipationChannels; ++c) {
    INFO("channel " << c);
    CHECK(e.dissipated[c] > -1e-15);
  }
}

TEST_CASE("a moving wall's work enters the ledger", "[dem]") {
  // A floor pushed up into a resting bed does work on it; the ledger must account for it.
  Scene scene = test::scene_from(R"(
[simulation]
dt_fraction = 0.05
[particles]
count = 300
radius = 0.6e-3
region_min = [-0.004, 0.0, -0.004]
region_max = [0.004, 0.01, 0.004]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
velocity = [0, 0.05, 0]
[[wall]]
type = "cylinder"
origin = [0, 0.02, 0]
axis = [0, 1, 0]
radius = 0.0058
length = 0.06
capped = false
)");
  dem::World& w = *scene.world;
  test::run_for(w, 0.1);
  const dem::EnergyTotals e = w.energy();
  CHECK(e.wall_work > 0.5 * w.initial_energy());
  CHECK(std::abs(w.balance_error()) < 0.01);
}
