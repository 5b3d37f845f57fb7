// Stopping-distance regressions: a filled container stops on the floor, an empty one does not,
// and more fill stops it sooner. Reference values and tolerances come from runs over several
// seeds (validation/stopping_seeds.md): the tolerance is the seed-to-seed spread, because
// a different compiler or CPU changes the round-off and hence the chaotic trajectory as much as
// a different seed does.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coupling/stop_scene.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

namespace {
nlohmann::json run(const std::string& toml, const std::string& name, const std::vector<Override>& o = {}) {
  const std::string dir = (fs::temp_directory_path() / ("drumroll_stop_" + name)).string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  run_scenario(parse_scenario(toml, name + ".toml", o), opt);
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("a filled container stops on the floor, sooner with more fill; an empty one does not", "[coupling][long]") {
  const auto light = run(test::stop_scene(1200, 4), "light");
  const auto heavy = run(test::stop_scene(2400, 4), "heavy");
  const auto empty = run(test::stop_scene(0, 4, 3.0), "empty");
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
