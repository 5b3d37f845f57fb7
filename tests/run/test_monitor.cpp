// RunOptions::monitor and catch_signals, the hooks an embedding (the Python module) runs a
// scenario through: the monitor sees the settling and then every 64th step, and returning true
// ends the run as SIGINT does, with a checkpoint; without catch_signals the run leaves the
// process's signal handlers alone.
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <vector>

#include "restart/checkpoint_file.hpp"
#include "run/run.hpp"

namespace fs = std::filesystem;
using namespace drumroll;

namespace {

const std::string kQuick = DRUMROLL_SOURCE_DIR "/scenarios/ramp_release_quick.toml";
std::vector<Override> tiny(const std::string& t_end) {
  return {{"particles.count", "150"}, {"particles.settle_time", "0.15"}, {"simulation.t_end", t_end}};
}

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drumroll_monitor_" + name);
  fs::remove_all(d);
  return d.string();
}

int g_seen_signal = 0;
extern "C" void remember_signal(int sig) { g_seen_signal = sig; }

}  // namespace

TEST_CASE("a monitor sees the settling and every 64th step, and ends the run with a checkpoint", "[run]") {
  std::vector<RunProgress> seen;
  RunOptions o;
  o.quiet = true, o.threads = 2, o.out_dir = fresh_dir("stop");
  o.monitor = [&](const RunProgress& p) {
    seen.push_back(p);
    return !p.settling && p.t >= 0.1;
  };
  const RunResult r = run_scenario(load_scenario(kQuick, tiny("0.3")), o);
  CHECK(r.status == RunStatus::Interrupted);
  CHECK(r.message.rfind("interrupted by the caller at t = 0.1", 0) == 0);
  CHECK(fs::exists(restart::checkpoint_path(o.out_dir)));
  REQUIRE(seen.size() > 2);
  CHECK(seen.front().settling);
  CHECK(seen.front().t_end == 0.15);
  const RunProgress& last = seen.back();
  CHECK_FALSE(last.settling);
  CHECK(last.step % 64 == 0);
  CHECK(last.t >= 0.1);
  CHECK(last.t_end == 0.3);
  CHECK(last.total_steps > last.step);
  CHECK(last.particles == 150);
  CHECK(restart::read_checkpoint_header(restart::checkpoint_path(o.out_dir)).steps == last.step);
}

TEST_CASE("without catch_signals a run keeps the process's SIGINT handler", "[run]") {
  const auto before = std::signal(SIGINT, remember_signal);
  RunOptions o;
  o.quiet = true, o.threads = 1, o.out_dir = fresh_dir("signals");
  o.catch_signals = false;
  bool raised = false;
  o.monitor = [&](const RunProgress& p) {
    if (!p.settling && !raised) std::raise(SIGINT), raised = true;  // reaches remember_signal, not the run's
    return false;
  };
  const RunResult r = run_scenario(load_scenario(kQuick, tiny("0.01")), o);
  CHECK(r.status == RunStatus::Completed);
  CHECK(g_seen_signal == SIGINT);
  CHECK(std::signal(SIGINT, before) == remember_signal);
}
