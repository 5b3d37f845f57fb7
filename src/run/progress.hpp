#pragma once
// Progress lines on stderr for long runs: simulated time, steps/s, particle-steps/s, ETA.
#include <cstdint>

namespace drumroll {

class Progress {
 public:
  Progress(double every_seconds, bool quiet);
  void update(double t, double t_end, std::int64_t steps, std::size_t particles);
  void finish() const {}

 private:
  double every_, start_, last_;
  std::int64_t last_steps_ = 0;
  bool quiet_;
};

}  // namespace drumroll
