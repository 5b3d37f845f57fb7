#include "run/run.hpp"

#include <omp.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <sstream>

#include "run/run_recorder.hpp"
#include "run/run_scene.hpp"
#include "run/run_start.hpp"
#include "run/settling.hpp"

namespace drumroll {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int, old_term, old_xfsz;
  SignalGuard() {
    g_signal.store(0);
    old_int = std::signal(SIGINT, on_signal);
    old_term = std::signal(SIGTERM, on_signal);
    // A file size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
    // instead of killing the run with a core dump.
    old_xfsz = std::signal(SIGXFSZ, SIG_IGN);
  }
  ~SignalGuard() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    std::signal(SIGXFSZ, old_xfsz);
  }
};

RunResult interrupted_while_settling(const Scenario& s, const std::string& out_dir, double t) {
  RunResult r;
  r.out_dir = out_dir;
  r.status = RunStatus::Interrupted;
  r.message = "interrupted by signal " + std::to_string(g_signal.load()) + " while settling the bed, at t = " +
              std::to_string(t) + " s of at most " + std::to_string(s.population.settle_time) +
              " s: nothing written, nothing to resume (checkpoints begin with the time loop)";
  return r;
}

// Velocity Verlet steps of the grains with the container moved around each, until t_end, a
// signal, instability, or the container's stop; the recorder samples and checkpoints between.
// Returns why the run went unstable, if it did.
std::optional<std::string> time_loop(const RunScene& rs, RunRecorder& recorder, RunResult& result) {
  dem::World& world = *rs.scene.world;
  coupling::ContainerMotion* motion = rs.motion.get();
  std::optional<std::string> trouble = recorder.unstable_at_start();
  if (const auto& why = recorder.ended_at_start()) result.status = RunStatus::Stopped, result.message = *why;
  try {
    while (world.steps() < rs.schedule.total_steps && !trouble && result.status == RunStatus::Completed) {
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->before_step(world);
      }
      world.step();
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->after_step(world);
      }
      trouble = recorder.after_step();
      if (g_signal.load() != 0) {
        result.status = RunStatus::Interrupted;
        result.message = "interrupted by signal " + std::to_string(g_signal.load()) + " at t = " +
                         std::to_string(world.time()) + " s";
        break;
      }
      if (auto why = recorder.ended()) {
        result.status = RunStatus::Stopped, result.message = *why;
        break;
      }
      if (!trouble) recorder.checkpoint_if_due();
    }
  } catch (const dem::InstabilityError& e) {
    trouble = std::string(e.what()) + "; the time step " + std::to_string(world.dt()) + " s is " +
              std::to_string(world.dt() / rs.scene.limits.critical) + " x the critical step";
  }
  return trouble;
}

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::ostream& log = std::cerr;
  std::ostringstream silent;
  std::ostream& info = options.quiet ? static_cast<std::ostream&>(silent) : log;
  const double wall_start = omp_get_wtime();

  // 1. Where the run starts: a new folder, or a checkpoint (read and checked against this build).
  const RunStart start = resolve_start(s, options, log);
  info << "drumroll " << DRUMROLL_VERSION << ": " << s.file << " -> " << start.out_dir << " ("
       << omp_get_max_threads() << " threads)\n";
  // Signals are caught from here on: settling a paper-sized bed takes half an hour.
  SignalGuard signals;
  // 2. The scene: walls, grains, world, the bed settled, the container motion, the schedule.
  RunScene rs;
  try {
    rs = prepare_scene(s, {start.state(), true, [] { return g_signal.load() != 0; }}, info);
  } catch (const SettlingInterrupted& e) {
    RunResult r = interrupted_while_settling(s, start.out_dir, e.time);
    log << "drumroll: " << r.message << "\n";
    return r;
  }
  for (const std::string& note : rs.schedule.notes) info << "drumroll: note: " << note << "\n";
  // 3. The records: outputs opened (or reopened and the state restored from the checkpoint).
  RunRecorder recorder(s, rs, start, options, wall_start, info, log);
  // 4. The time loop, and 5. the results.
  RunResult result;
  result.out_dir = start.out_dir;
  const std::optional<std::string> trouble = time_loop(rs, recorder, result);
  recorder.finish(result, trouble);
  return result;
}

}  // namespace drumroll
