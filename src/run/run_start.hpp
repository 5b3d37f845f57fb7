#pragma once
// Where a run begins: a new output folder, or the checkpoint an earlier run left in its folder.
// This is the one place a resumed run differs from a new one before its state is restored.
#include <iosfwd>
#include <optional>
#include <string>

#include "restart/checkpoint_file.hpp"
#include "run/run.hpp"

namespace drumroll {

struct RunStart {
  std::string out_dir;
  std::optional<restart::Checkpoint> checkpoint;  // set when resuming

  const restart::StateArchive* state() const { return checkpoint ? &checkpoint->state : nullptr; }
};

// The output folder (RunOptions::out_dir, else [output] dir, else out/<scenario>) for a new run;
// with RunOptions::resume_dir, that folder's checkpoint, read and checked against this build and
// scenario (CheckpointError when it cannot continue; a warning on `log` when accepted from
// another build).
RunStart resolve_start(const Scenario& s, const RunOptions& options, std::ostream& log);

}  // namespace drumroll
