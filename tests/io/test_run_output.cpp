// A run leaves run.h5 (series, snapshots, final state), run.xdmf and summary.json; a run that goes
// unstable stops, says so, and leaves those files readable.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/hdf5_file.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"

using namespace drumroll;
namespace fs = std::filesystem;

namespace {
const char* kBed = R"(
[simulation]
t_end = 0.02
[particles]
count = 200
radius = 0.6e-3
region_min = [-0.003, 0.0, -0.003]
region_max = [0.003, 0.015, 0.003]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[output]
series_every = 1e-3
snapshot_every = 0.01
)";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("a run writes its series, snapshots, final state, XDMF and summary", "[io]") {
  const std::string dir = (fs::temp_directory_path() / "drumroll_test_output").string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  const RunResult r = run_scenario(parse_scenario(kBed, "bed.toml"), opt);
  CHECK(r.status == RunStatus::Completed);

  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t rows, cols;
  for (const char* name : {"t", "kinetic_energy", "potential_energy", "elastic_energy", "dissipated_normal",
                           "dissipated_tangential", "dissipation_power_normal", "dissipation_power_tangential",
                           "contacts", "work_walls"}) {
    INFO(name);
    const auto v = io::read_doubles(f.get(), std::string("/series/") + name, rows, cols);
    CHECK((rows == 21 || rows == 22));  // t = 0, 1 ms, ..., 20 ms, and the end if it falls between
  }
  const auto x = io::read_doubles(f.get(), "/final/position", rows, cols);
  CHECK(rows == 200);
  CHECK(cols == 3);
  io::read_doubles(f.get(), "/final/orientation", rows, cols);
  CHECK(cols == 4);
  CHECK(io::exists(f.get(), "/snapshots/000001/dissipation_rate_tangential"));
  CHECK(fs::exists(dir + "/run.xdmf"));

  const auto j = read_json(dir + "/summary.json");
  for (const char* key : {"steps", "t_end", "particles", "wall_time_s", "particle_steps_per_second"}) CHECK(j.contains(key));
  for (const char* key : {"initial", "kinetic", "potential", "elastic", "dissipated_normal", "dissipated_tangential",
                          "work_walls", "balance_error"})
    CHECK(j["energy"].contains(key));
  CHECK(j["particles"] == 200);
  CHECK(std::abs(j["energy"]["balance_error"].get<double>()) < 0.01);
}

TEST_CASE("a run at the critical step stops as unstable and leaves valid output", "[io]") {
  const std::string dir = (fs::temp_directory_path() / "drumroll_test_unstable").string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  const std::string toml = std::string(kBed) + "\n";
  Scenario s = parse_scenario(toml, "bed.toml", {{"simulation.dt_fraction", "1.0"}, {"simulation.t_end", "0.2"},
                                                 {"particles.count", "1500"}, {"particles.region_max", "[0.003, 0.08, 0.003]"}});
  const RunResult r = run_scenario(s, opt);
  CHECK(r.status == RunStatus::Unstable);
  CHECK(r.exit_code() != 0);
  CHECK_THAT(r.message, Catch::Matchers::Contains("critical step"));
  const auto j = read_json(dir + "/summary.json");
  CHECK(j["status"] == "unstable");
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t rows, cols;
  const auto ke = io::read_doubles(f.get(), "/series/kinetic_energy", rows, cols);
  CHECK(rows > 1);
  for (double v : ke) CHECK(std::isfinite(v));
}

TEST_CASE("snapshot dissipation rates are the grains' losses over the last complete series interval", "[io]") {
  // dt = 10 us: a series sample every 100 steps. A snapshot on a sample shows each grain's losses
  // over the interval that just ended; one between samples, over the interval before it. Either
  // way their sum over the grains is that series row's power (the same losses, summed the other
  // way).
  const std::string snapshot_every = GENERATE(as<std::string>{}, "0.01", "0.0105");
  const int snapshot_steps = snapshot_every == "0.01" ? 1000 : 1050;
  const std::string dir = (fs::temp_directory_path() / "drumroll_test_snapshot_rates").string();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir, opt.quiet = true;
  const RunResult r = run_scenario(parse_scenario(kBed, "bed.toml",
                                                  {{"simulation.dt", "1e-5"}, {"simulation.t_end", "0.04"},
                                                   {"output.snapshot_every", snapshot_every}}),
                                   opt);
  REQUIRE(r.status == RunStatus::Completed);
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t rows, cols;
  const auto pn = io::read_doubles(f.get(), "/series/dissipation_power_normal", rows, cols);
  const auto pt = io::read_doubles(f.get(), "/series/dissipation_power_tangential", rows, cols);
  REQUIRE(rows == 41);
  int dissipating = 0;
  for (int k = 1; k * snapshot_steps <= 4000; ++k) {
    const std::string g = "/snapshots/00000" + std::to_string(k);
    const auto rn = io::read_doubles(f.get(), g + "/dissipation_rate_normal", rows, cols);
    const auto rt = io::read_doubles(f.get(), g + "/dissipation_rate_tangential", rows, cols);
    double sn = 0, st = 0;
    for (double v : rn) sn += v;
    for (double v : rt) st += v;
    const int row = k * snapshot_steps / 100;  // the last sample at or before the snapshot
    INFO("snapshot every " << snapshot_every << " s, snapshot " << k << ": series " << pn[row] << " / " << pt[row]
                           << " W, grains " << sn << " / " << st);
    CHECK(sn == Approx(pn[row]).epsilon(1e-9).margin(1e-15));
    CHECK(st == Approx(pt[row]).epsilon(1e-9).margin(1e-15));
    dissipating += pn[row] > 0 && pt[row] > 0;
  }
  CHECK(dissipating >= 2);  // the grains land on the plane within the run
}
