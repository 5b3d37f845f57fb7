// The frozen-fill check: a container with its fill glued at the bottom rolls as an eccentric
// rigid cylinder. Rolling without slip conserves energy: 1/2 I_P w^2 = E_0 - M g y_c, with
// I_P = I_c + M |c - P|^2 about the contact point P.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "coupling/free_rolling.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;

TEST_CASE("a container with a glued fill rolls as an eccentric rigid cylinder", "[coupling]") {
  const std::string file = std::string(DRUMROLL_SOURCE_DIR) + "/scenarios/frozen_fill.toml";
  const Scenario s = load_scenario(file, {{"particles.count", "600"}, {"particles.settle_time", "0.15"}});
  std::ostringstream log;
  test::Coupled c{build_scene(s, coupling::initial_container_pose(s), log), nullptr};
  c.motion = coupling::make_container_motion(s, *c.scene.world, c.scene.container_wall, log);
  REQUIRE(c.scene.world->particles().empty());  // the fill went into the rigid body
  const auto& free = dynamic_cast<const coupling::FreeRolling&>(*c.motion);
  const rigid::ContainerBody& b = free.rigid().body();
  REQUIRE(b.com_offset.norm() > 1e-3);  // eccentric: the fill lies at the bottom
  const double g = 9.81, th = s.ramp.angle_deg * kPi / 180, R = s.container.outer_radius;
  const double e0 = free.rigid().kinetic_energy() + free.rigid().potential_energy();
  const Vec3 n(std::sin(th), std::cos(th), 0);
  int checked = 0;
  for (int k = 1; k <= 8; ++k) {
    const int steps = static_cast<int>(0.05 / c.scene.world->dt());
    for (int q = 0; q < steps; ++q) c.step();
    const rigid::RigidState st = free.rigid().state();
    if (st.axis.x() > -0.02) break;  // still on the ramp
    const Vec3 P = st.axis - R * n;  // contact point on the ramp
    const Vec3 d = st.com - P;
    const double IP = b.inertia + b.mass * (d.x() * d.x() + d.y() * d.y());
    const double expected = std::sqrt(2 * (e0 - b.mass * g * st.com.y()) / IP);
    INFO("t = " << c.scene.world->time());
    CHECK(std::abs(st.omega) == Approx(expected).epsilon(0.01));
    CHECK(st.axis_velocity().norm() == Approx(std::abs(st.omega) * R).epsilon(0.01));  // no slip
    ++checked;
  }
  CHECK(checked >= 4);
}
