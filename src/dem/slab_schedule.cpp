#include "dem/slab_schedule.hpp"

#include <algorithm>

namespace drumroll::dem {

void SlabSchedule::plan(const NeighborList& nlist, int threads) {
  slabs_ = static_cast<std::int64_t>(nlist.slab_start.size()) - 1;
  run_ = std::clamp<std::int64_t>(slabs_ / 16, 2, 8);
  runs_ = (slabs_ + run_ - 1) / run_;
  auto first_entry_of_run = [&](std::int64_t r) { return nlist.start[nlist.slab_start[std::min(slabs_, r * run_)]]; };
  for (int phase = 0; phase < 2; ++phase) {
    if (static_cast<std::int64_t>(seconds_[phase].size()) != runs_) seconds_[phase].assign(runs_, 0.0);
    std::vector<double>& cost = cost_[phase];
    cost.resize(runs_ + 1);
    cost[0] = 0;
    for (std::int64_t r = 0; r < runs_; ++r) cost[r + 1] = cost[r] + seconds_[phase][r];
    if (!(cost[runs_] > 0))  // no times yet: candidates
      for (std::int64_t r = 0; r <= runs_; ++r) cost[r] = static_cast<double>(first_entry_of_run(r));
    blocks_[phase].reset(threads);
  }
}

void SlabSchedule::grains(const NeighborList& nlist, std::int64_t r, int phase, std::int64_t& first,
                          std::int64_t& end) const {
  // The final run has no next run to write into: all of it goes in the first phase.
  const bool final_run = r == runs_ - 1;
  const std::int64_t last = std::min(slabs_, (r + 1) * run_) - 1;
  const std::int64_t first_slab = phase == 0 ? r * run_ : (final_run ? last + 1 : last);
  const std::int64_t end_slab = (phase == 0 && !final_run) ? last : last + 1;
  first = nlist.slab_start[first_slab], end = nlist.slab_start[end_slab];
}

std::int64_t SlabSchedule::first_run_of_thread(int t, int threads, int phase) const {
  if (t == threads) return runs_;
  const std::vector<double>& cost = cost_[phase];
  const double target = cost[runs_] * t / threads;
  // the first run whose preceding runs' cost reaches target
  return static_cast<std::int64_t>(std::lower_bound(cost.begin(), cost.begin() + runs_, target) - cost.begin());
}

void SlabSchedule::assign(int t, int threads) {
  for (int phase = 0; phase < 2; ++phase)
    blocks_[phase].set(t, first_run_of_thread(t, threads, phase), first_run_of_thread(t + 1, threads, phase));
}

}  // namespace drumroll::dem
