#pragma once
// Progress lines on stderr for long runs: simulated time, steps/s, particle-steps/s, ETA, and
// the host's steal over the interval where the machine reports it (host_steal.hpp).
#include <cstdint>
#include <optional>

#include "run/host_steal.hpp"

namespace drumroll {

class Progress {
 public:
  // The run (or its resumed part) starts from simulated time `t_start` and step `step_start`.
  Progress(double every_seconds, bool quiet, double t_start = 0, std::int64_t step_start = 0);
  void update(double t, double t_end, std::int64_t steps, std::size_t particles);
  void finish() const {}
  // The steal's share of the machine's CPU time since this object was made (quiet or not).
  std::optional<double> steal_since_start() const;

 private:
  double every_, start_, last_, t_start_;
  std::int64_t last_steps_ = 0;
  bool quiet_;
  std::optional<CpuTicks> start_ticks_, last_ticks_;
};

}  // namespace drumroll
