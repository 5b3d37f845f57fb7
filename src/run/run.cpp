#include "run/run.hpp"

#include <omp.h>

#include <atomic>
#include <csignal>
#include <functional>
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
  Handler old_int = SIG_ERR, old_term = SIG_ERR, old_xfsz;
  explicit SignalGuard(bool catch_signals) {
    g_signal.store(0);
    if (catch_signals) old_int = std::signal(SIGINT, on_signal), old_term = std::signal(SIGTERM, on_signal);
    // A file size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
    // instead of killing the run with a core dump.
    old_xfsz = std::signal(SIGXFSZ, SIG_IGN);
  }
  ~SignalGuard() {
    if (old_int != SIG_ERR) std::signal(SIGINT, old_int);
    if (old_term != SIG_ERR) std::signal(SIGTERM, old_term);
    std::signal(SIGXFSZ, old_xfsz);
  }
};

// Who ended the run early: a signal, or the embedding's monitor (RunOptions::monitor).
std::string interrupted_by() {
  return g_signal.load() != 0 ? "by signal " + std::to_string(g_signal.load()) : std::string("by the caller");
}

using StopRequested = std::function<bool(const RunProgress&)>;

RunResult interrupted_while_settling(const Scenario& s, const std::string& out_dir, double t) {
  RunResult r;
  r.out_dir = out_dir;
  r.status = RunStatus::Interrupted;
  r.message = "interrupted " + interrupted_by() + " while settling the bed, at t = " +
              std::to_string(t) + " s of at most " + std::to_string(s.population.settle_time) +
              " s: nothing written, nothing to resume (checkpoints begin with the time loop)";
  return r;
}

// Velocity Verlet steps of the grains with the container moved around each, until t_end, a
// signal, instability, or the container's stop; the recorder samples and checkpoints between.
// Returns why the run went unstable, if it did.
std::optional<std::string> time_loop(const Scenario& s, const RunScene& rs, RunRecorder& recorder,
                                     const StopRequested& stop_requested, RunResult& result) {
  dem::World& world = *rs.scene.world;
  coupling::ContainerMotion* motion = rs.motion.get();
  std::optional<std::string> trouble = recorder.unstable_at_start();
  if (const auto& why = recorder.ended_at_start()) result.status = RunStatus::Stopped, result.message = *why;
  // The caller's stop test runs every kStopCheck steps.
  constexpr std::int64_t kStopCheck = 64;
  try {
    while (world.steps() < rs.schedule.total_steps && !trouble && result.status == RunStatus::Completed) {
      if (motion) {
        {
          dem::ScopedTimer t(world.profile().coupling);
          motion->before_step(world);
        }
        world.step();
      } else {
        // Nothing moves the container between steps: run to the next step anything reads the
        // grains at, or the next stop test, in one go.
        world.steps(std::min(recorder.steps_to_next_record(), kStopCheck - world.steps() % kStopCheck));
      }
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->after_step(world);
      }
      trouble = recorder.after_step();
      const std::int64_t k = world.steps();
      if (g_signal.load() != 0 ||
          (k % kStopCheck == 0 &&
           stop_requested({false, world.time(), s.simulation.t_end, k, rs.schedule.total_steps, world.particles().size()}))) {
        result.status = RunStatus::Interrupted;
        result.message = "interrupted " + interrupted_by() + " at t = " + std::to_string(world.time()) + " s";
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

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Stopped: return "stopped";
    case RunStatus::Unstable: return "unstable";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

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
  SignalGuard signals(options.catch_signals);
  const StopRequested stop_requested = [&](const RunProgress& p) {
    return g_signal.load() != 0 || (options.monitor && options.monitor(p));
  };
  // 2. The scene: walls, grains, world, the bed settled, the container motion, the schedule.
  RunScene rs;
  const auto settling_stop = [&](const dem::World& w) {
    return stop_requested({true, w.time(), s.population.settle_time, w.steps(), 0, w.particles().size()});
  };
  try {
    rs = prepare_scene(s, {start.state(), true, settling_stop}, info);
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
  const std::optional<std::string> trouble = time_loop(s, rs, recorder, stop_requested, result);
  recorder.finish(result, trouble);
  return result;
}

}  // namespace drumroll
