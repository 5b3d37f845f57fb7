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

TEST_CASE("a container given as a triangle mesh rolls like the analytic one", "[coupling]") {
  // The paper's drum tessellated finely (96 x 8 side facets, fan caps) against the analytic
  // cylinder: the same fill rolled for 0.3 s travels the same way to within the faceting.
  const std::string stl = (fs::temp_directory_path() / "drumroll_container.stl").string();
  {
    std::ofstream o(stl);
    o << "solid c\n";
    const double R = 0.0375, L = 0.2;
    const int ns = 96, nz = 8;
    auto facet = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      o << "facet normal 0 0 0\nouter loop\n";
      for (const Vec3* v : {&a, &b, &c}) o << "vertex " << v->x() << " " << v->y() << " " << v->z() << "\n";
      o << "endloop\nendfacet\n";
    };
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < ns; ++j) {
        const double a0 = 2 * kPi * j / ns, a1 = 2 * kPi * (j + 1) / ns;
        const double z0 = -L / 2 + L * i / nz, z1 = -L / 2 + L * (i + 1) / nz;
        const Vec3 p00(R * std::cos(a0), R * std::sin(a0), z0), p10(R * std::cos(a1), R * std::sin(a1), z0);
        const Vec3 p01(R * std::cos(a0), R * std::sin(a0), z1), p11(R * std::cos(a1), R * std::sin(a1), z1);
        facet(p00, p10, p11), facet(p00, p11, p01);
      }
    for (double z : {-L / 2, L / 2})
      for (int j = 0; j < ns; ++j) {
        const double a0 = 2 * kPi * j / ns, a1 = 2 * kPi * (j + 1) / ns;
        facet(Vec3(0, 0, z), Vec3(R * std::cos(a0), R * std::sin(a0), z), Vec3(R * std::cos(a1), R * std::sin(a1), z));
      }
    o << "endsolid c\n";
  }
  auto travel = [&](const std::vector<Override>& o) {
    test::Coupled c = test::coupled_from(test::small_container(300), o);
    for (int k = 0; k < static_cast<int>(0.3 / c.scene.world->dt()); ++k) c.step();
    return c.motion->sample();
  };
  const auto analytic = travel({});
  const auto mesh = travel({{"container.mesh", "\"" + stl + "\""}});
  CHECK(analytic.vx > 0.1);
  CHECK(mesh.vx == Approx(analytic.vx).epsilon(0.03));
  CHECK(mesh.x == Approx(analytic.x).epsilon(0.01));
}

TEST_CASE("sub-cycling the coupling stays close to exchanging every step", "[coupling]") {
  auto speed_at = [&](int substeps) {
    test::Coupled c = test::coupled_from(test::small_container(300), {{"motion.substeps", std::to_string(substeps)}});
    for (int k = 0; k < static_cast<int>(0.3 / c.scene.world->dt()); ++k) c.step();
    return c.motion->sample();
  };
  const auto one = speed_at(1), five = speed_at(5);
  CHECK(five.vx == Approx(one.vx).epsilon(0.02));
  CHECK(five.x == Approx(one.x).epsilon(0.005));
}
