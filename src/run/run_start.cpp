#include "run/run_start.hpp"

#include <ostream>

namespace drumroll {

RunStart resolve_start(const Scenario& s, const RunOptions& options, std::ostream& log) {
  RunStart start;
  if (options.resume_dir.empty()) {
    start.out_dir = !options.out_dir.empty() ? options.out_dir : !s.output.dir.empty() ? s.output.dir : "out/" + s.name;
    return start;
  }
  start.out_dir = options.resume_dir;
  const std::string path = restart::checkpoint_path(options.resume_dir);
  start.checkpoint = restart::read_checkpoint(path);
  const std::string warning = restart::check_compatible(start.checkpoint->header, path, DRUMROLL_VERSION, s.state_keys,
                                                        options.accept_other_build);
  if (!warning.empty()) log << "drumroll: warning: " << warning << "\n";
  if (s.container.frozen_fill)
    throw restart::CheckpointError(s.file + ": container.frozen_fill runs are checks of a few seconds and cannot be resumed");
  return start;
}

}  // namespace drumroll
