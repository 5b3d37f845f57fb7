// The command line: `check` validates, `run` writes results, bad input exits non-zero with the
// message on stderr.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {
struct Outcome {
  int code;
  std::string output;
};
Outcome shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}
std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

TEST_CASE("drumroll check accepts the shipped scenarios", "[cli]") {
  for (const auto& entry : fs::directory_iterator(fs::path(DRUMROLL_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    const Outcome o = shell(std::string(DRUMROLL_BINARY) + " check --no-forecast " + entry.path().string());
    INFO(o.output);
    CHECK(o.code == 0);
  }
}

TEST_CASE("drumroll rejects bad input with exit code 2 and names the key", "[cli]") {
  const std::string f = write("cli_bad.toml", "[contact]\nk_n = -1\n[[particle]]\nradius=1e-3\ndensity=1000\nposition=[0,0,0]\n");
  const Outcome o = shell(std::string(DRUMROLL_BINARY) + " run " + f + " --quiet");
  CHECK(o.code == 2);
  CHECK_THAT(o.output, Contains("cli_bad.toml") && Contains("contact.k_n") && Contains("-1"));
  const Outcome s = shell(std::string(DRUMROLL_BINARY) + " check " + f + " --set contact.k_n=600");
  CHECK(s.code == 0);
}

TEST_CASE("a unit of the wrong dimension exits with code 2 naming the file and the key and the value", "[cli]") {
  const std::string check = std::string(DRUMROLL_BINARY) + " check " DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_quick.toml";
  const Outcome mm = shell(check + " --set 'ramp.angle_deg=\"20 mm\"'");
  CHECK(mm.code == 2);
  CHECK_THAT(mm.output, Contains("ramp_release_quick.toml") && Contains("ramp.angle_deg") && Contains("20 mm") &&
                            Contains("wrong unit"));
  const Outcome rate = shell(check + " --set 'stop.spin=\"0.2 /s\"'");
  CHECK(rate.code == 2);
  CHECK_THAT(rate.output, Contains("stop.spin") && Contains("0.2 /s") && Contains("angular velocity"));
  CHECK(shell(check + " --set 'ramp.angle_deg=\"20 deg\"' --set 'stop.spin=\"2 rpm\"'").code == 0);
}

TEST_CASE("drumroll run --set overrides keys and writes results", "[cli]") {
  const std::string f = write("cli_ok.toml", "[simulation]\nt_end = 0.001\n[[particle]]\nradius=1e-3\ndensity=1000\nposition=[0,0.002,0]\n"
                                             "[[wall]]\ntype=\"plane\"\nnormal=[0,1,0]\n");
  const std::string out = (fs::temp_directory_path() / "cli_ok_out").string();
  fs::remove_all(out);  // a summary.json of an earlier run must not pass for this one's
  const Outcome o = shell(std::string(DRUMROLL_BINARY) + " run " + f + " --out " + out + " --set simulation.t_end=0.002 --threads 1");
  INFO(o.output);
  CHECK(o.code == 0);
  CHECK_THAT(o.output, Contains(out));
  std::ifstream in(out + "/summary.json");
  REQUIRE(in);
  const nlohmann::json summary = nlohmann::json::parse(in);
  // The run takes round(t_end / dt) steps: it ends within half a step of the overriding 0.002 s,
  // not at the file's 0.001 s.
  const double dt = summary["dt"].get<double>(), t = summary["t_end"].get<double>();
  CHECK(std::abs(t - 0.002) <= 0.5 * dt * (1 + 1e-9));
}

TEST_CASE("drumroll run reports progress while settling and while running", "[cli]") {
  const std::string out = (fs::temp_directory_path() / "cli_progress_out").string();
  const std::string scenario = std::string(DRUMROLL_SOURCE_DIR) + "/scenarios/ramp_release_quick.toml";
  const Outcome o = shell(std::string(DRUMROLL_BINARY) + " run " + scenario + " --out " + out +
                          " --threads 1 --set particles.count=300 --set particles.settle_time=0.1"
                          " --set particles.settle_speed=1e-9 --set simulation.t_end=0.02 --set output.progress_every=0.02");
  INFO(o.output);
  CHECK(o.code == 0);
  CHECK_THAT(o.output, Contains("settling: t = ") && Contains("ETA at most") && Contains("rms grain speed"));
  CHECK_THAT(o.output, Contains("particle-steps/s  ETA"));
}

TEST_CASE("a signal while the bed settles stops the run cleanly with exit code 130 and says so", "[cli]") {
  const std::string out = (fs::temp_directory_path() / "cli_settle_term_out").string();
  fs::remove_all(out);
  const std::string scenario = std::string(DRUMROLL_SOURCE_DIR) + "/scenarios/ramp_release_quick.toml";
  // Settling that would last minutes (no speed is low enough to end it early), stopped after 2 s.
  const Outcome o = shell("timeout --preserve-status -s TERM 2 " + std::string(DRUMROLL_BINARY) + " run " + scenario +
                          " --out " + out + " --threads 1 --set particles.count=300 --set particles.settle_time=20"
                          " --set particles.settle_speed=1e-12");
  INFO(o.output);
  CHECK(o.code == 130);
  CHECK_THAT(o.output, Contains("while settling the bed") && Contains("nothing to resume"));
  CHECK_FALSE(fs::exists(out + "/run.h5"));
}

TEST_CASE("--fidelity sets the level's knobs, and the summary and the closing report say which and what", "[cli]") {
  const std::string f = write("cli_fidelity.toml", "[simulation]\nt_end = 0.002\n[particles]\ncount = 40\nradius = 1e-3\n"
                                                   "settle_time = 0\nregion_min = [-0.01, 0.001, -0.01]\n"
                                                   "region_max = [0.01, 0.02, 0.01]\n[[wall]]\ntype=\"plane\"\nnormal=[0,1,0]\n");
  const std::string out = (fs::temp_directory_path() / "cli_fidelity_out").string();
  fs::remove_all(out);
  const Outcome o = shell(std::string(DRUMROLL_BINARY) + " run " + f + " --out " + out +
                          " --fidelity draft --set particles.coarse_grain=1.25 --threads 1");
  INFO(o.output);
  REQUIRE(o.code == 0);
  CHECK_THAT(o.output, Contains("fidelity draft: set simulation.dt_fraction = 0.2") &&
                           Contains("kept as given: particles.coarse_grain = 1.25"));
  std::ifstream in(out + "/summary.json");
  REQUIRE(in);
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s["fidelity"]["level"] == "draft");
  CHECK(s["fidelity"]["applied"]["simulation.dt_fraction"] == "0.2");
  CHECK(s["fidelity"]["kept"]["particles.coarse_grain"] == "1.25");
  // The band that applies, or null with the file that would hold it.
  CHECK(s["fidelity"].contains("expected_error"));
  CHECK_THAT(s["fidelity"]["source"].get<std::string>(), Contains("bands.json"));
  CHECK_THAT(o.output, Contains("error band of draft: "));
  CHECK(s["dt_fraction_of_critical"].get<double>() == Approx(0.2));
  CHECK(s["particles"].get<int>() == 20);  // 40 / 1.25^3 = 20.48
  const Outcome bad = shell(std::string(DRUMROLL_BINARY) + " check " + f + " --fidelity quick");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.output, Contains("--fidelity quick") && Contains("draft, design, publication"));
}

TEST_CASE("--accuracy picks a level from the default job's measured bands, or refuses", "[cli]") {
  const std::string scene = std::string(DRUMROLL_SOURCE_DIR) + "/scenarios/ramp_release_quick.toml";
  // Any level meets a tolerance of 1000 %: the cheapest, draft, is chosen and its band printed.
  const Outcome loose = shell(std::string(DRUMROLL_BINARY) + " check " + scene + " --no-forecast --accuracy distance=1000%");
  INFO(loose.output);
  CHECK(loose.code == 0);
  CHECK_THAT(loose.output, Contains("chose draft") && Contains("error band of draft: worst of"));
  // No level is exact: the publication level's own seeds scatter about their mean.
  const Outcome exact = shell(std::string(DRUMROLL_BINARY) + " check " + scene + " --no-forecast --accuracy distance=0%");
  INFO(exact.output);
  CHECK(exact.code == 2);
  CHECK_THAT(exact.output, Contains("no level meets") && Contains("publication distance within"));
}
