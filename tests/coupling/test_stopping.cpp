// Stopping-distance regressions: a filled container stops on the floor, an empty one does not,
// and more fill stops it sooner. Reference values and tolerances come from runs over several
// seeds (validation/stopping_seeds.md): the tolerance is the seed-to-seed spread, because
// a different compiler or CPU changes the round-off and hence the chaotic trajectory as much as
// a different seed does.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run/run.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

namespace {
// From validation/stopping_seeds.md (seeds 4-7).
constexpr double kLightMean = 0.1035, kLightSpread = 0.0014;
constexpr double kHeavyMean = 0.0480, kHeavySpread = 0.0026;

nlohmann::json run(const std::string& name, const std::vector<Override>& o) {
  const std::string dir = (fs::temp_directory_path() / ("drumroll_stop_" + name)).string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  run_scenario(load_scenario(std::string(DRUMROLL_SOURCE_DIR) + "/scenarios/stop_regression.toml", o), opt);
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("a filled container stops on the floor, sooner with more fill; an empty one does not", "[coupling][long]") {
  const auto light = run("light", {{"particles.count", "1200"}});
  const auto heavy = run("heavy", {{"particles.count", "2400"}});
  const auto empty = run("empty", {{"particles.count", "0"}, {"simulation.t_end", "3.0"}});
  REQUIRE_FALSE(light["stopping_distance_m"].is_null());
  REQUIRE_FALSE(heavy["stopping_distance_m"].is_null());
  const double dl = light["stopping_distance_m"], dh = heavy["stopping_distance_m"];
  WARN("stopping distance: 1200 grains " << dl << " m at " << light["stop_time_s"] << " s; 2400 grains " << dh
                                           << " m at " << heavy["stop_time_s"] << " s");
  CHECK(dl > 0.0);
  CHECK(dh > 0.0);
  CHECK(dh < dl);
  // Seed-to-seed spread (validation/stopping_seeds.md): mean +- 3 standard deviations.
  CHECK(dl == Approx(kLightMean).margin(3 * kLightSpread));
  CHECK(dh == Approx(kHeavyMean).margin(3 * kHeavySpread));
  CHECK(empty["stopping_distance_m"].is_null());  // still rolling on the floor
  CHECK(empty["container"]["final_speed"].get<double>() > 0.3);
}
