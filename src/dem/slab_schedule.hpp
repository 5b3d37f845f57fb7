#pragma once
// The contact pass's schedule over the neighbour list's slabs (neighbor_list.hpp). Slabs go in
// runs of consecutive slabs, in two phases: first every run but its last slab, the runs in
// parallel and each swept in order by one thread, so the next slab's grains, loaded as partners,
// are still in cache when their own turn comes; then the runs' last slabs (each writes into the
// next run's first slab, and no two of them meet), in parallel. Two slabs of one phase are never
// adjacent (runs are at least two slabs long), and the runs depend on the slab count only: every
// grain's contributions arrive in the same order whatever the thread count.
//
// Each thread owns one block of consecutive runs per phase rather than taking runs as it comes
// free: its runs are then the grains the integrator's static split gives the same thread, which
// stay in that core's cache. The blocks hold about equal shares of the time each run took at the
// last step (smoothed), or, with no times yet, of candidates: a run's cost is not proportional to
// its candidates (touching super-quadric pairs cost far more than the rest). A thread done with
// its block takes what is left of the others from their ends (run_blocks.hpp). Which thread
// evaluates a run changes no sum.
#include <cstdint>
#include <vector>

#include "dem/neighbor_list.hpp"
#include "dem/run_blocks.hpp"

namespace drumroll::dem {

class SlabSchedule {
 public:
  // Outside the parallel region, before each pass: the runs over the list's slabs, their costs
  // from the kept times (reset when the run count changed), room for `threads` blocks.
  void plan(const NeighborList& nlist, int threads);
  std::int64_t runs() const { return runs_; }
  // Grains [first, end) of run r in phase 0 or 1.
  void grains(const NeighborList& nlist, std::int64_t r, int phase, std::int64_t& first, std::int64_t& end) const;
  // In the parallel region, by each thread for itself before a barrier: its blocks of runs.
  void assign(int t, int threads);
  // Thread t's next run of the phase, -1 once none is left.
  std::int64_t take(int phase, int t) { return blocks_[phase].take(t); }
  // The time run r of the phase took, smoothed into its kept cost (each run by one thread).
  void record(int phase, std::int64_t r, double seconds) {
    double& kept = seconds_[phase][r];
    kept = kept > 0 ? 0.5 * (kept + seconds) : seconds;
  }

 private:
  std::int64_t first_run_of_thread(int t, int threads, int phase) const;

  std::int64_t slabs_ = 0, run_ = 2, runs_ = 0;
  std::vector<double> seconds_[2];  // per run: the smoothed time of its evaluation
  std::vector<double> cost_[2];     // per run boundary: the running sum of the costs
  RunBlocks blocks_[2];
};

}  // namespace drumroll::dem
