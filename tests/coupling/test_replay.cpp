// A free run writes its own kinematics; replaying them as a prescribed motion must reproduce its
// grain dissipation history. The replay follows the 20 ms trace, interpolated linearly, so it
// cannot match a chaotic free run grain for grain: it must match the totals and the events.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coupling/small_container.hpp"
#include "io/hdf5_file.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

namespace {
nlohmann::json summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}
// Time of the largest dissipation power (normal + tangential) within [t0, t1].
double peak_time(const std::string& dir, double t0, double t1) {
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t n, c;
  const auto t = io::read_doubles(f.get(), "/series/t", n, c);
  const auto pn = io::read_doubles(f.get(), "/series/dissipation_power_normal", n, c);
  const auto pt = io::read_doubles(f.get(), "/series/dissipation_power_tangential", n, c);
  double best = -1, when = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (t[i] >= t0 && t[i] <= t1 && pn[i] + pt[i] > best) best = pn[i] + pt[i], when = t[i];
  return when;
}
}  // namespace

TEST_CASE("replaying a free run's kinematics reproduces its dissipation history", "[coupling]") {
  const fs::path root = fs::temp_directory_path() / "drumroll_replay";
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string bed = (root / "bed.h5").string(), free_dir = (root / "free").string(),
                    replay_dir = (root / "replay").string();
  RunOptions opt;
  opt.quiet = true;
  opt.out_dir = free_dir;
  const std::string base = test::small_container(600, 0.8);
  run_scenario(parse_scenario(base, "small.toml", {{"particles.save_settled", "\"" + bed + "\""}}), opt);
  opt.out_dir = replay_dir;
  run_scenario(parse_scenario(base, "small.toml",
                              {{"particles.from", "\"" + bed + "\""},
                               {"motion.mode", "\"prescribed\""},
                               {"motion.kinematics", "\"" + free_dir + "/kinematics.csv\""}}),
               opt);
  const auto a = summary(free_dir), b = summary(replay_dir);
  const double da = a["energy"]["dissipated_total"], db = b["energy"]["dissipated_total"];
  INFO("dissipated: free " << da << " J, replay " << db << " J");
  CHECK(db == Approx(da).epsilon(0.05));  // totals within 5 %
  CHECK(b["energy"]["tangential_share"].get<double>() == Approx(a["energy"]["tangential_share"].get<double>()).margin(0.03));
  // The largest dissipation event while rolling down and at the junction, within 20 ms.
  CHECK(peak_time(replay_dir, 0.05, 0.8) == Approx(peak_time(free_dir, 0.05, 0.8)).margin(0.02));
  CHECK(std::abs(b["energy"]["balance_error"].get<double>()) < 0.01);  // work_walls closes the replay's ledger
  // The replayed container went where the free one went.
  CHECK(b["container"]["final_x"].get<double>() == Approx(a["container"]["final_x"].get<double>()).margin(0.005));
}
