#include "run/progress.hpp"

#include <omp.h>

#include <cstdio>

namespace drumroll {

Progress::Progress(double every_seconds, bool quiet, double t_start, std::int64_t step_start)
    : every_(every_seconds), start_(omp_get_wtime()), last_(start_), t_start_(t_start), last_steps_(step_start),
      quiet_(quiet), start_ticks_(read_cpu_ticks()), last_ticks_(start_ticks_) {}

void Progress::update(double t, double t_end, std::int64_t steps, std::size_t particles) {
  if (quiet_ || (steps & 63) != 0) return;  // look at the clock every 64 steps only
  const double now = omp_get_wtime();
  if (now - last_ < every_) return;
  const double rate = static_cast<double>(steps - last_steps_) / (now - last_);
  const double elapsed = now - start_;
  const double eta = t > t_start_ ? elapsed * (t_end - t) / (t - t_start_) : 0.0;
  const int e = static_cast<int>(eta);
  const std::optional<CpuTicks> ticks = read_cpu_ticks();
  const std::optional<double> steal = steal_share(last_ticks_, ticks);
  char steal_text[32] = "";
  if (steal) std::snprintf(steal_text, sizeof steal_text, "  host steal %.0f %%", 100.0 * *steal);
  std::fprintf(stderr, "  t = %.4f / %.4f s  %5.1f %%  %.3g steps/s  %.3g particle-steps/s  ETA %02d:%02d:%02d%s\n", t,
               t_end, 100.0 * t / t_end, rate, rate * static_cast<double>(particles), e / 3600, (e / 60) % 60, e % 60,
               steal_text);
  last_ = now;
  last_ticks_ = ticks;
  last_steps_ = steps;
}

std::optional<double> Progress::steal_since_start() const { return steal_share(start_ticks_, read_cpu_ticks()); }

}  // namespace drumroll
