#pragma once
// `drumroll sweep SWEEP.toml`: every case of the sweep, each a child `drumroll run`, several at
// once on this machine or spread over MPI ranks; finished cases are skipped on a rerun; at the end
// rank 0 writes the table (sweep.csv, sweep.json) and the stopping-distance plot.
#include <iosfwd>
#include <optional>
#include <string>

#include "sweep/mpi_ranks.hpp"
#include "sweep/sweep_spec.hpp"

namespace drumroll::sweep {

struct SweepOptions {
  std::string exe;                // the drumroll binary the cases run with
  std::optional<int> only_case;   // run just this case (a Slurm array task)
  bool table_only = false;        // run nothing; gather the table from the case folders
  int threads_per_case = 0;       // overrides the sweep file when > 0
  bool accept_other_build = false;  // resume checkpoints another build wrote (run --accept-other-build)
};

// Returns the process exit code: 0 when every case ran (whatever its result), 130 if interrupted.
int run_sweep(const SweepSpec& spec, const SweepOptions& options, const Ranks& ranks, std::ostream& log);

// Writes OUT/sweep.slurm (a job array, one case per task) and OUT/sweep_table.slurm.
void emit_slurm(const SweepSpec& spec, const std::string& exe, std::ostream& log);

}  // namespace drumroll::sweep
