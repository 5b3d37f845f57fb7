#pragma once
// Checkpoint files: a StateArchive in HDF5 with a header saying which build and which scenario
// wrote it. Writing is atomic (temporary file, flushed to disk, then renamed over the old
// checkpoint), so a crash mid-write leaves the previous checkpoint intact.
#include <string>
#include <utility>
#include <vector>

#include "restart/state_archive.hpp"

namespace drumroll::restart {

// Bumped whenever what a checkpoint holds, or how a run reads it, changes.
inline constexpr int kCheckpointFormat = 1;

struct CheckpointHeader {
  int format = kCheckpointFormat;
  std::string drumroll_version;
  std::string scenario_file;
  std::vector<std::pair<std::string, std::string>> scenario_keys;  // Scenario::state_keys
  double time = 0;
  std::int64_t steps = 0;
};

struct Checkpoint {
  CheckpointHeader header;
  StateArchive state;
};

// The checkpoint of a run folder.
std::string checkpoint_path(const std::string& dir);

void write_checkpoint(const std::string& path, const CheckpointHeader& header, const StateArchive& state);
// Throw CheckpointError if the file is missing or is not a drumroll checkpoint.
Checkpoint read_checkpoint(const std::string& path);
CheckpointHeader read_checkpoint_header(const std::string& path);

// Throws CheckpointError, naming the first keys that differ, unless a run of this build with
// these scenario keys may continue from `saved`.
void check_compatible(const CheckpointHeader& saved, const std::string& path, const std::string& version,
                      const std::vector<std::pair<std::string, std::string>>& scenario_keys);

}  // namespace drumroll::restart
