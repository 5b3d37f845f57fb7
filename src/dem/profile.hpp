#pragma once
// Wall-clock time per phase of the step, printed by `drumroll run --profile`.
#include <omp.h>

#include <cstdint>

namespace drumroll::dem {

struct Profile {
  double integrate = 0, walls_move = 0, neighbors = 0, pair_contacts = 0, wall_contacts = 0;
  double ledger = 0, output = 0, coupling = 0;
  std::int64_t rebuilds = 0, sorts = 0;
};

class ScopedTimer {
 public:
  explicit ScopedTimer(double& sink) : sink_(sink), t0_(omp_get_wtime()) {}
  ~ScopedTimer() { sink_ += omp_get_wtime() - t0_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& sink_;
  double t0_;
};

}  // namespace drumroll::dem
