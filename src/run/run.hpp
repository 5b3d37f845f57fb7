#pragma once
// A whole run: scene set-up, the time loop with its sampling, snapshots, progress and stability
// watch, and the outputs (run.h5, run.xdmf, summary.json, kinematics.csv).
#include <cstdint>
#include <functional>
#include <string>

#include "scenario/scenario.hpp"

namespace drumroll {

// Where a run is, for RunOptions::monitor.
struct RunProgress {
  bool settling = false;        // the generated bed settles before t = 0: t, t_end are the settling's
  double t = 0, t_end = 0;      // simulated time now and at the end (settling: settle_time, at most) [s]
  std::int64_t step = 0;        // steps done
  std::int64_t total_steps = 0; // steps of the time loop (0 while settling)
  std::size_t particles = 0;    // grains stepped
};

struct RunOptions {
  std::string out_dir;  // overrides [output] dir
  int threads = 0;      // 0 = OpenMP default
  bool profile = false; // print the per-phase timing at the end
  bool quiet = false;   // no progress lines
  std::string resume_dir;  // continue the run in this folder from its checkpoint.h5
  bool accept_other_build = false;  // resume a checkpoint of another build (with a warning)
  double flush_seconds = 5.0;  // run.h5 reaches the operating system at least this often (wall time)
  // SIGINT and SIGTERM end the run cleanly (the command line); an embedding with handlers of its
  // own (Python) keeps them and stops the run through `monitor` instead.
  bool catch_signals = true;
  // Called every 64 steps of the time loop and every 2 ms of simulated settling, from the thread
  // that runs the scenario; returning true ends the run as a signal does (with a checkpoint in
  // the time loop). It decides itself how often to do real work (Python: look at its signals,
  // call a callback).
  std::function<bool(const RunProgress&)> monitor;
};

enum class RunStatus { Completed, Stopped, Unstable, Interrupted };

// "completed", "stopped", "unstable", "interrupted": as summary.json and the Python module spell it.
const char* status_name(RunStatus s);

struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;
  std::string out_dir;
  int exit_code() const { return status == RunStatus::Unstable ? 3 : status == RunStatus::Interrupted ? 130 : 0; }
};

// Throws InputError for bad input, restart::CheckpointError for a checkpoint that cannot be
// resumed and io::WriteError when an output cannot be written (full disk, file size limit: the
// run stops there; the message names the file and the reason, and says which checkpoint can
// resume it); numerical trouble ends the run with status Unstable.
RunResult run_scenario(const Scenario& s, const RunOptions& options);

}  // namespace drumroll
