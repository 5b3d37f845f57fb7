#pragma once
// A whole run: scene set-up, the time loop with its sampling, snapshots, progress and stability
// watch, and the outputs (run.h5, run.xdmf, summary.json, kinematics.csv).
#include <string>

#include "scenario/scenario.hpp"

namespace drumroll {

struct RunOptions {
  std::string out_dir;  // overrides [output] dir
  int threads = 0;      // 0 = OpenMP default
  bool profile = false; // print the per-phase timing at the end
  bool quiet = false;   // no progress lines
  std::string resume_dir;  // continue the run in this folder from its checkpoint.h5
  bool accept_other_build = false;  // resume a checkpoint of another build (with a warning)
  double flush_seconds = 5.0;  // run.h5 reaches the operating system at least this often (wall time)
};

enum class RunStatus { Completed, Stopped, Unstable, Interrupted };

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
