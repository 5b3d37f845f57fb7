// Sweeps: the cases a sweep file names, a local run and an `mpirun -np 2` run giving the same
// table, a killed sweep resuming without redoing finished cases, a failed case not stopping the rest.
#include <catch2/catch.hpp>
#include <csignal>
#include <spawn.h>
#include <sys/wait.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "restart/checkpoint_file.hpp"
#include "scenario/input_error.hpp"
#include "sweep/case_runner.hpp"
#include "sweep/sweep_spec.hpp"

extern char** environ;

using namespace drumroll;
namespace fs = std::filesystem;

namespace {

std::string write_sweep(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / ("drumroll_sweep_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / (name + ".toml")).string();
  std::ofstream(file) << "[sweep]\nbase = \"" DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_quick.toml\"\nout = \""
                      << (dir / "out").string() << "\"\n"
                      << body;
  return file;
}

// The tiny scene of scenarios/sweeps/tiny.toml: 150 coarse spheres, 0.6 s, friction x seed.
const char* kTinyCases = R"(
[set]
"particles.count" = 150
"particles.settle_time" = 0.15
"simulation.t_end" = 0.6
[vary]
"contact.friction" = [0.3, 0.7]
"particles.seed" = [1, 2]
)";

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

nlohmann::json table(const std::string& file) {
  std::ifstream in(fs::path(file).parent_path() / "out" / "sweep.json");
  return nlohmann::json::parse(in)["cases"];
}

// The table without the wall times, which differ from run to run.
nlohmann::json results(nlohmann::json cases) {
  for (auto& c : cases) c.erase("wall_time_s");
  return cases;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One case at a time, so a kill lands while later cases are still to come.
std::string one_case_at_a_time(const std::string& file) {
  std::string text = slurp(file);
  text.insert(text.find("out = "), "parallel = 1\n");
  std::ofstream(file) << text;
  return file;
}

// `drumroll sweep FILE` in a process group of its own, so one kill can take it and its running case.
pid_t spawn_sweep_in_own_group(const std::string& file) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::string exe = DRUMROLL_BINARY, sub = "sweep", arg = file;
  char* argv[] = {exe.data(), sub.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), nullptr, &attr, argv, environ);
  posix_spawnattr_destroy(&attr);
  REQUIRE(rc == 0);
  return pid;
}

}  // namespace

TEST_CASE("a sweep's cases are the product of its varied values, the last fastest", "[sweep]") {
  const std::string file = write_sweep("expand", R"(
[set]
simulation.t_end = 0.5
[vary]
"contact.friction" = [0.3, 0.7]
particles.count = { from = 100, to = 300, count = 3 }
"ramp.angle_deg" = { from = 10.0, to = 11.0, count = 3 }
)");
  const sweep::SweepSpec s = sweep::load_sweep(file);
  REQUIRE(s.vary.size() == 3);
  CHECK(s.fixed.size() == 1);
  CHECK(s.fixed[0].key == "simulation.t_end");
  CHECK(s.vary[1].values == std::vector<std::string>{"100", "200", "300"});
  CHECK(s.vary[2].values == std::vector<std::string>{"10.0", "10.5", "11.0"});
  const auto cases = sweep::expand_cases(s);
  REQUIRE(cases.size() == 18);
  CHECK(cases[0].name == "case_0000");
  CHECK(cases[1].parameters[2].value == "10.5");
  CHECK(cases[3].parameters[1].value == "200");
  CHECK(cases[17].parameters[0].value == "0.7");
  CHECK(cases[17].overrides().size() == 4);
}

TEST_CASE("linked cases change several keys together, times the varied ones", "[sweep]") {
  const std::string file = write_sweep("linked", R"(
[[case]]
"particles.count" = 1500
"particles.radius_min" = 1.8e-3
[[case]]
"particles.count" = 3000
"particles.radius_min" = 1.4e-3
[vary]
"particles.seed" = [1, 2]
)");
  const sweep::SweepSpec s = sweep::load_sweep(file);
  const auto cases = sweep::expand_cases(s);
  REQUIRE(cases.size() == 4);
  CHECK(sweep::parameter_keys(s) == std::vector<std::string>{"particles.count", "particles.radius_min", "particles.seed"});
  CHECK(cases[1].parameters[0].value == "1500");
  CHECK(cases[1].parameters[2].value == "2");
  CHECK(cases[2].parameters[1].value == "0.0014");
  CHECK(cases[3].name == "case_0003");
}

TEST_CASE("bad sweep files are refused naming the file and key", "[sweep]") {
  const auto refused = [](const std::string& body, const std::string& says) {
    const std::string file = write_sweep("bad", body);
    try {
      sweep::load_sweep(file);
      FAIL("accepted: " << body);
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(file) && Catch::Matchers::Contains(says));
    }
  };
  refused("[vary]\n\"contact.friction\" = []\n", "vary.contact.friction");
  refused("[vary]\n\"contact.friction\" = 0.3\n", "give a list of values or a range");
  refused("[vary]\nx = { from = 1, to = 2 }\n", "vary.x");
  refused("[vary]\nx = { from = 1, to = 2, count = 0 }\n", "vary.x.count");
  refused("[varry]\n", "unknown table 'varry'");
  refused("[set]\n\"contact.friction\" = 0.3\n[vary]\n\"contact.friction\" = [0.5]\n", "both in [set] and varied");
}

TEST_CASE("a sweep under mpirun -np 2 gives the same table as the local run", "[sweep]") {
  const std::string local = write_sweep("local", kTinyCases), mpi = write_sweep("mpi", kTinyCases);
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + local + " 2>/dev/null") == 0);
  REQUIRE(sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe " +
             std::string(DRUMROLL_BINARY) + " sweep " + mpi + " 2>/dev/null") == 0);
  const nlohmann::json a = table(local), b = table(mpi);
  REQUIRE(a.size() == 4);
  for (const auto& c : a) CHECK(c["status"] == "completed");
  CHECK(results(a) == results(b));
  CHECK(a[0]["contact.friction"] == 0.3);
  CHECK(a[0]["dissipated_total"].get<double>() > 0);
  // More friction, more dissipation by shear in the same time.
  CHECK(a[2]["dissipated_tangential"].get<double>() > a[0]["dissipated_tangential"].get<double>());
}

TEST_CASE("a sweep killed midway resumes without redoing finished cases", "[sweep]") {
  const std::string file = one_case_at_a_time(write_sweep("killed", kTinyCases));
  const fs::path out = fs::path(file).parent_path() / "out";
  const pid_t sweep_pid = spawn_sweep_in_own_group(file);
  const fs::path first = out / "case_0000" / "result.json";
  for (int i = 0; i < 3000 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(fs::exists(first));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the second case is under way
  REQUIRE(::kill(-sweep_pid, SIGKILL) == 0);
  int status = 0;
  waitpid(sweep_pid, &status, 0);
  for (int i = 0; i < 100 && ::kill(-sweep_pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  REQUIRE_FALSE(fs::exists(out / "case_0003" / "result.json"));
  const auto first_written = fs::last_write_time(first);

  const std::string log = (fs::path(file).parent_path() / "rerun.log").string();
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>" + log) == 0);
  CHECK_THAT(slurp(log), Catch::Matchers::Contains("skips 1 finished case"));
  CHECK_THAT(slurp(log), !Catch::Matchers::Contains("started case_0000"));
  CHECK(fs::last_write_time(first) == first_written);
  for (const auto& c : table(file)) CHECK(c["status"] == "completed");
}

TEST_CASE("a case stopped by SIGTERM continues from its checkpoint when the sweep is rerun", "[sweep]") {
  const std::string file = one_case_at_a_time(write_sweep("term", kTinyCases));
  const fs::path out = fs::path(file).parent_path() / "out";
  const pid_t sweep_pid = spawn_sweep_in_own_group(file);
  // The first case's time loop is under way once its run.h5 exists (settling is over).
  const fs::path running = out / "case_0000" / "run.h5";
  for (int i = 0; i < 3000 && !fs::exists(running); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(fs::exists(running));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  REQUIRE(::kill(sweep_pid, SIGTERM) == 0);  // the sweep forwards it to the running case
  int status = 0;
  waitpid(sweep_pid, &status, 0);
  REQUIRE(fs::exists(out / "case_0000" / "checkpoint.h5"));
  REQUIRE_FALSE(fs::exists(out / "case_0003" / "result.json"));

  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  std::ifstream in((out / "case_0000" / "summary.json").string());
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s["resumed_at_s"].size() == 1);
  CHECK(s["resumed_at_s"][0].get<double>() > 0.0);
  for (const auto& c : table(file)) CHECK(c["status"] == "completed");
}

TEST_CASE("a case stopped by SIGTERM while settling is interrupted, not failed, and runs again", "[sweep]") {
  // A bed that cannot settle early (settle_speed 0) keeps the case in its settling for seconds.
  const std::string file = write_sweep("term_settling", R"(
[set]
"particles.count" = 1500
"particles.settle_time" = 5.0
"particles.settle_speed" = 1e-12
"simulation.t_end" = 0.05
[vary]
"contact.friction" = [0.5]
)");
  const fs::path out = fs::path(file).parent_path() / "out";
  const pid_t sweep_pid = spawn_sweep_in_own_group(file);
  const fs::path log = out / "case_0000" / "log.txt";
  for (int i = 0; i < 3000 && !fs::exists(log); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  REQUIRE_FALSE(fs::exists(out / "case_0000" / "run.h5"));  // still settling
  REQUIRE(::kill(sweep_pid, SIGTERM) == 0);
  int status = 0;
  waitpid(sweep_pid, &status, 0);
  std::ifstream in((out / "case_0000" / "result.json").string());
  const nlohmann::json r = nlohmann::json::parse(in);
  CHECK(r["status"] == "interrupted");
  CHECK_THAT(r["message"].get<std::string>(), Catch::Matchers::Contains("while settling"));
  CHECK(sweep::finished_result(sweep::expand_cases(sweep::load_sweep(file))[0], (out / "case_0000").string()).is_null());
}

TEST_CASE("a failed case is reported in the table and does not stop the others", "[sweep]") {
  const std::string file = write_sweep("failed", R"(
[set]
"particles.count" = 100
"particles.settle_time" = 0.05
"simulation.t_end" = 0.05
[vary]
"contact.friction" = [0.5, -1.0]
)");
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  const nlohmann::json t = table(file);
  CHECK(t[0]["status"] == "completed");
  CHECK(t[1]["status"] == "failed");
  CHECK_THAT(t[1]["message"].get<std::string>(), Catch::Matchers::Contains("contact.friction"));
  const std::string csv = slurp((fs::path(file).parent_path() / "out" / "sweep.csv").string());
  CHECK_THAT(csv, Catch::Matchers::Contains("failed"));
}

TEST_CASE("--emit-slurm writes a job array with one task per case", "[sweep]") {
  const std::string file = write_sweep("slurm", kTinyCases);
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " --emit-slurm >/dev/null") == 0);
  const std::string script = slurp((fs::path(file).parent_path() / "out" / "sweep.slurm").string());
  CHECK_THAT(script, Catch::Matchers::Contains("#SBATCH --array=0-3"));
  CHECK_THAT(script, Catch::Matchers::Contains("--case $SLURM_ARRAY_TASK_ID"));
  CHECK(fs::exists(fs::path(file).parent_path() / "out" / "sweep_table.slurm"));
}

namespace {
// One short case that writes a checkpoint (at its end); `friction` is its one varied value.
std::string checkpointed_case(const std::string& friction) {
  return R"(
[set]
"particles.count" = 100
"particles.settle_time" = 0.05
"simulation.t_end" = 0.05
"output.checkpoint_every" = 0.02
[vary]
"contact.friction" = [)" + friction + "]\n";
}

// The sweep file with its first `from` replaced by `to`.
void edit(const std::string& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  std::ofstream(file) << text.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("a case whose scenario is refused keeps its checkpoint to resume once the value is fixed", "[sweep]") {
  const std::string file = write_sweep("keep", checkpointed_case("0.5"));
  const fs::path dir = fs::path(file).parent_path();
  const fs::path checkpoint = dir / "out" / "case_0000" / "checkpoint.h5";
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  REQUIRE(fs::exists(checkpoint));
  const std::string saved = slurp(checkpoint.string());

  // The value mistyped: the case fails naming the key, and its checkpoint is left as it was.
  edit(file, "[0.5]", "[-0.5]");
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  CHECK(table(file)[0]["status"] == "failed");
  CHECK_THAT(table(file)[0]["message"].get<std::string>(), Catch::Matchers::Contains("contact.friction"));
  REQUIRE(fs::exists(checkpoint));
  CHECK(slurp(checkpoint.string()) == saved);

  // Put right: the case continues from that checkpoint.
  edit(file, "[-0.5]", "[0.5]");
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  CHECK(table(file)[0]["status"] == "completed");
  std::ifstream in((dir / "out" / "case_0000" / "summary.json").string());
  CHECK(nlohmann::json::parse(in)["resumed_at_s"].size() == 1);
}

TEST_CASE("a checkpoint of another scenario is set aside and not deleted and the case starts again", "[sweep]") {
  const std::string file = write_sweep("aside", checkpointed_case("0.5"));
  const fs::path dir = fs::path(file).parent_path();
  const fs::path checkpoint = dir / "out" / "case_0000" / "checkpoint.h5";
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  REQUIRE(fs::exists(checkpoint));
  const std::string saved = slurp(checkpoint.string());

  edit(file, "[0.5]", "[0.6]");
  const std::string log = (dir / "rerun.log").string();
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>" + log) == 0);
  CHECK(table(file)[0]["status"] == "completed");
  const fs::path aside = checkpoint.string() + ".superseded";
  REQUIRE(fs::exists(aside));
  CHECK(slurp(aside.string()) == saved);
  CHECK_THAT(slurp(log), Catch::Matchers::Contains("contact.friction") && Catch::Matchers::Contains("set aside as " + aside.string()));
  std::ifstream in((dir / "out" / "case_0000" / "summary.json").string());
  CHECK(nlohmann::json::parse(in).value("resumed_at_s", nlohmann::json::array()).empty());
}

TEST_CASE("a checkpoint of another build is set aside, or resumed with --accept-other-build", "[sweep]") {
  const std::string file = write_sweep("other_build", checkpointed_case("0.5"));
  const fs::path dir = fs::path(file).parent_path();
  const fs::path case_dir = dir / "out" / "case_0000";
  const std::string checkpoint = (case_dir / "checkpoint.h5").string();
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>/dev/null") == 0);
  const std::string other = "rev 0123456789ab; GNU 99.1.0; -march=x86-64; flags -O2; bullet-float64 3.17; eigen 3.3.9";
  const auto as_other_build = [&] {
    restart::Checkpoint c = restart::read_checkpoint(checkpoint);
    c.header.build = other;
    restart::write_checkpoint(checkpoint, c.header, c.state);
    fs::remove(case_dir / "result.json");  // the case is unfinished again
  };
  const auto resumes = [&] {
    std::ifstream in((case_dir / "summary.json").string());
    return nlohmann::json::parse(in).value("resumed_at_s", nlohmann::json::array()).size();
  };

  as_other_build();
  const std::string log = (dir / "rerun.log").string();
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " 2>" + log) == 0);
  CHECK_THAT(slurp(log), Catch::Matchers::Contains("another build") && Catch::Matchers::Contains("set aside"));
  CHECK(fs::exists(checkpoint + ".superseded"));
  CHECK(resumes() == 0);

  as_other_build();
  REQUIRE(sh(std::string(DRUMROLL_BINARY) + " sweep " + file + " --accept-other-build 2>" + log) == 0);
  CHECK(table(file)[0]["status"] == "completed");
  CHECK(resumes() == 1);
  CHECK_THAT(slurp(log), Catch::Matchers::Contains(other) && Catch::Matchers::Contains("may differ"));
  CHECK_THAT(slurp((case_dir / "log.txt").string()), Catch::Matchers::Contains("warning") && Catch::Matchers::Contains(other));
  std::ifstream about((case_dir / "case.json").string());
  CHECK(nlohmann::json::parse(about).contains("checkpoint_of_other_build"));
  CHECK_FALSE(fs::exists(checkpoint + ".superseded.2"));
}
