// `drumroll check` assembles the scene as `run` does: the same refusals with the same exit code
// and message, and the facts a user wants before a long run.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

struct Outcome {
  int code;
  std::string out, err;
};

Outcome shell(const std::string& cmd) {
  const fs::path err = fs::temp_directory_path() / "drumroll_check_stderr.txt";
  std::string out;
  FILE* p = popen((cmd + " 2>" + err.string()).c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  std::ifstream in(err);
  std::string e((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WEXITSTATUS(status), out, e};
}

std::string error_line(const std::string& err) {
  const auto at = err.find("drumroll: error:");
  return at == std::string::npos ? std::string() : err.substr(at, err.find('\n', at) - at);
}

const std::string kQuick = DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_quick.toml";
const std::string kBin = DRUMROLL_BINARY;

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST_CASE("check refuses every scene that run refuses, with the same exit code and message", "[cli]") {
  const std::string garbage = write("drumroll_not_a_bed.h5", "not HDF5 at all\n");
  const std::string short_trace = write("drumroll_short_trace.csv", "t,vx,vy,omega\n0,0,0,0\n0.01,0,0,0\n");
  const std::string outside = write("drumroll_outside.toml",
                                    "[[particle]]\nradius = 1e-3\ndensity = 1000\nposition = [0, -0.01, 0]\n"
                                    "[[wall]]\ntype = \"plane\"\nnormal = [0, 1, 0]\n");
  struct Case {
    std::string what, file, sets, expect;  // expect: a fragment of the message
  };
  const std::vector<Case> cases = {
      {"grains larger than the container", kQuick,
       "--set particles.radius_min=0.04 --set particles.radius_max=0.05", "particles"},
      {"a release point on the transition arc", kQuick, "--set container.start_distance=0.05", "container.start_distance"},
      {"a release point beyond the ramp", kQuick, "--set container.start_distance=0.6", "container.start_distance"},
      {"a step above the critical step", kQuick, "--set simulation.dt=1e-3 --set simulation.dt_fraction=0.1", "dt"},
      {"a ramp scene with sideways gravity", kQuick, "--set 'simulation.gravity=[9.81, 0, 0]'", "simulation.gravity"},
      {"a settled bed that is not HDF5", kQuick, "--set 'particles.from=\"" + garbage + "\"'", garbage},
      {"a trace shorter than the run", kQuick,
       "--set 'motion.mode=\"prescribed\"' --set 'motion.kinematics=\"" + short_trace + "\"'", short_trace},
      {"a grain below its floor", outside, "", "outside"},
      {"a frozen fill under prescribed motion", kQuick,
       "--set container.frozen_fill=true --set 'motion.mode=\"prescribed\"' --set 'motion.kinematics=\"" + short_trace + "\"'",
       "container.frozen_fill"},
  };
  const std::string out = (fs::temp_directory_path() / "drumroll_check_parity").string();
  for (const Case& c : cases) {
    fs::remove_all(out);
    const Outcome check = shell(kBin + " check " + c.file + " " + c.sets);
    const Outcome run = shell(kBin + " run " + c.file + " " + c.sets + " --quiet --out " + out);
    INFO(c.what << "\ncheck: " << check.err << "\nrun: " << run.err);
    CHECK(check.code == 2);
    CHECK(run.code == 2);
    CHECK_THAT(error_line(check.err), Contains(c.expect));
    CHECK(error_line(check.err) == error_line(run.err));
    CHECK_FALSE(fs::exists(out + "/run.h5"));  // refused before anything was written
  }
}

TEST_CASE("check prints the grains, the container, the step and the cost before a run", "[cli]") {
  const Outcome o = shell(kBin + " check " + kQuick + " --threads 1");
  INFO(o.out << o.err);
  REQUIRE(o.code == 0);
  CHECK_THAT(o.out, Contains("grains: 4250 (4250 spheres, 0 super-quadrics)"));
  CHECK_THAT(o.out, Contains("container: 0.045 kg, I = 7.2e-05 kg m^2"));
  CHECK_THAT(o.out, Contains("forecast:") && Contains("steps/s") && Contains("on 1 threads"));
  // The step count is round(t_end / dt) and the particle-steps count the settling steps too.
  std::smatch m;
  REQUIRE(std::regex_search(o.out, m, std::regex("time step ([0-9.e+-]+) s = ([0-9.e+-]+) x critical step ([0-9.e+-]+) s")));
  const double dt = std::stod(m[1]), fraction = std::stod(m[2]), critical = std::stod(m[3]);
  CHECK(fraction == Approx(0.1).epsilon(1e-4));  // the scenario's dt_fraction
  CHECK(dt == Approx(0.1 * critical).epsilon(1e-4));
  REQUIRE(std::regex_search(o.out, m, std::regex("run: 2 s = ([0-9]+) steps, after settling for at most 0.4 s = ([0-9]+) steps; ([0-9.e+-]+) particle-steps")));
  const double steps = std::stod(m[1]), settle = std::stod(m[2]), particle_steps = std::stod(m[3]);
  CHECK(steps == Approx(std::round(2.0 / dt)).margin(1));
  CHECK(settle == Approx(std::ceil(0.4 / dt)).margin(1));
  CHECK(particle_steps == Approx(4250 * (steps + settle)).epsilon(1e-5));
  CHECK_THAT(o.out, Contains("ramp_release_quick.toml: ok"));
}

TEST_CASE("run and check warn about keys given and ignored, and the summary keeps the warning", "[cli]") {
  const std::string sets = " --set container.density=1200 --set simulation.t_end=0.002 --threads 1";
  const Outcome check = shell(kBin + " check --no-forecast " + kQuick + sets);
  CHECK(check.code == 0);
  CHECK_THAT(check.err, Contains("warning") && Contains("container.density = 1200") && Contains("container.mass is given"));
  const std::string out = (fs::temp_directory_path() / "drumroll_check_warned").string();
  fs::remove_all(out);
  const Outcome run = shell(kBin + " run " + kQuick + sets + " --quiet --set particles.settle_time=0.001 --out " + out);
  CHECK(run.code == 0);
  CHECK_THAT(run.err, Contains("container.density = 1200"));
  std::ifstream in(out + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(summary, Contains("container.density = 1200"));
}

TEST_CASE("a sweep refuses a negative --case instead of running every case", "[cli]") {
  const Outcome o = shell(kBin + " sweep " DRUMROLL_SOURCE_DIR "/validation/sweeps/calibrate_track.toml --case -3");
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Contains("--case -3"));
}

TEST_CASE("the command line refuses empty, binary and truncated scenario files with exit code 2, never a crash", "[cli]") {
  std::ifstream in(kQuick);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string binary(512, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<char>((i * 7919 + 13) % 256);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"drumroll_empty.toml", ""},
      {"drumroll_binary.toml", binary},
      {"drumroll_cut.toml", text.substr(0, text.find("[container]") + 14)},  // cut inside a table header's line
  };
  for (const auto& [name, content] : files) {
    const std::string f = write(name, content);
    for (const char* command : {" check ", " run "}) {
      const Outcome o = shell("timeout 60 " + kBin + command + f + (std::string(command) == " run " ? " --quiet" : ""));
      INFO(name << command << o.out << o.err);
      CHECK(o.code == 2);
      CHECK_THAT(o.out + o.err, Contains(name));
    }
  }
}
