#pragma once
// Checkpoint files: a StateArchive in HDF5 with a header saying which build and which scenario
// wrote it. Writing is atomic (temporary file, every HDF5 call and the close checked, flushed to
// disk, renamed over the old checkpoint, folder flushed), so a crash or a full disk mid-write
// leaves the previous checkpoint intact. Every dataset carries a CRC-32 of its bytes and the file
// a CRC-32 of the header and those, all verified on reading: a truncated or altered checkpoint is
// refused as corrupt instead of resumed.
#include <string>
#include <utility>
#include <vector>

#include "restart/state_archive.hpp"

namespace drumroll::restart {

// Bumped whenever what a checkpoint holds, or how a run reads it, changes (2: checksums and the
// build identity).
inline constexpr int kCheckpointFormat = 2;
// Format 1 (before checksums and build identities) is still read, as a checkpoint of another
// build: a run checkpointed before the change resumes with --accept-other-build, unchecked.
inline constexpr int kOldestCheckpointFormat = 1;

struct CheckpointHeader {
  int format = kCheckpointFormat;
  std::string drumroll_version;
  std::string build;  // build_identity() of the program that wrote it; empty in format 1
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

// Throws io::WriteError naming the file and the reason (the previous checkpoint is then untouched).
void write_checkpoint(const std::string& path, const CheckpointHeader& header, const StateArchive& state);
// Throw CheckpointError if the file is missing, is not a drumroll checkpoint, is of another
// format, or is corrupt (a checksum does not match; the header alone checks the header's).
Checkpoint read_checkpoint(const std::string& path);
CheckpointHeader read_checkpoint_header(const std::string& path);

// Throws CheckpointError, naming the first keys that differ, unless a run of this build with
// these scenario keys may continue from `saved`. A checkpoint of another build (version or
// build_identity()) is refused naming both, unless `accept_other_build`: then it is accepted and
// the returned warning (empty otherwise) says the result may differ from an uninterrupted run.
std::string check_compatible(const CheckpointHeader& saved, const std::string& path, const std::string& version,
                             const std::vector<std::pair<std::string, std::string>>& scenario_keys,
                             bool accept_other_build = false);

// CRC-32 (zlib's polynomial) of a byte range, continuing from `crc`.
std::uint32_t crc32_of(const void* data, std::size_t bytes, std::uint32_t crc = 0);

}  // namespace drumroll::restart
