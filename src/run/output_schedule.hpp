#pragma once
// The run's length and output intervals in whole steps, resolved once from the scenario and the
// time step, with a note for every interval the rounding changes.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace drumroll {

struct OutputSchedule {
  std::int64_t total_steps = 0;       // round(t_end / dt)
  std::int64_t series_every = 1;      // steps between series rows (at least 1)
  std::int64_t snapshot_every = 0;    // steps between snapshots, 0 = only the final state
  std::int64_t checkpoint_every = 0;  // steps between checkpoints, 0 = only at the end or a signal
  // One line per key whose value is not a whole number of steps: what it was rounded to.
  std::vector<std::string> notes;
};

OutputSchedule output_schedule(const Scenario& s, double dt);

}  // namespace drumroll
