// Two-way coupling: what the grains gain from the container wall the container loses, and the
// energy of grains and container together closes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coupling/free_rolling.hpp"
#include "coupling/small_container.hpp"
#include "run/run.hpp"
#include "support/fixtures.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

TEST_CASE("action equals reaction between the grains and the container", "[coupling]") {
  test::Coupled c = test::coupled_from(test::small_container(300));
  dem::World& w = *c.scene.world;
  auto momentum = [&] {
    Vec3 P = Vec3::Zero();
    double m = 0;
    for (std::size_t i = 0; i < w.particles().size(); ++i)
      P += w.particles().props.mass[i] * w.particles().state.v[i], m += w.particles().props.mass[i];
    return std::pair{P, m};
  };
  const auto [P0, mass] = momentum();
  const int steps = static_cast<int>(0.2 / w.dt());
  for (int k = 0; k < steps; ++k) c.step();
  const auto [P1, unused] = momentum();
  const auto& free = dynamic_cast<const coupling::FreeRolling&>(*c.motion);
  // Grains: gravity plus the wall's impulse; the container received the opposite impulse.
  const Vec3 gravity_impulse = mass * w.settings().gravity * w.time();
  const Vec3 from_wall = P1 - P0 - gravity_impulse;
  INFO("grains got " << from_wall.transpose() << ", container got " << free.impulse_from_grains().transpose());
  CHECK(from_wall.norm() > 0.5 * gravity_impulse.norm());  // the wall carried the fill
  const Vec3 mismatch = from_wall + free.impulse_from_grains();
  CHECK(std::abs(mismatch.x()) < 1e-3 * gravity_impulse.norm());
  CHECK(std::abs(mismatch.y()) < 1e-3 * gravity_impulse.norm());
}

TEST_CASE("the energy of grains and container together closes within 1 %", "[coupling]") {
  const std::string dir = (fs::temp_directory_path() / "drumroll_coupled_energy").string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  run_scenario(parse_scenario(test::small_container(400, 0.8), "small.toml"), opt);
  std::ifstream in(dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  INFO(j["energy"].dump(1));
  CHECK(j["energy"]["dissipated_total"].get<double>() > 0.02);
  CHECK(std::abs(j["energy"]["system_balance_error"].get<double>()) < 0.01);
  CHECK(std::abs(j["energy"]["balance_error"].get<double>()) < 0.01);
  CHECK(fs::exists(dir + "/kinematics.csv"));
}
