// The pair pass's work sharing: every run is taken exactly once, a thread's own runs in order,
// and the others' from their backs once its own are done.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <random>
#include <vector>

#include "dem/run_blocks.hpp"

using drumroll::dem::RunBlocks;

TEST_CASE("run blocks: own runs first and in order, then the others' from their backs", "[dem]") {
  RunBlocks blocks;
  blocks.reset(3);
  blocks.set(0, 0, 4);
  blocks.set(1, 4, 6);
  blocks.set(2, 6, 10);
  std::vector<std::int64_t> taken;
  for (std::int64_t r; (r = blocks.take(0)) >= 0;) taken.push_back(r);
  CHECK(taken == std::vector<std::int64_t>{0, 1, 2, 3, 5, 4, 9, 8, 7, 6});
  CHECK(blocks.take(1) == -1);

  // A reset empties every block, and a larger team gets room.
  blocks.reset(4);
  for (int t = 0; t < 4; ++t) CHECK(blocks.take(t) == -1);
  blocks.set(3, 2, 3);
  CHECK(blocks.take(1) == 2);
  CHECK(blocks.take(3) == -1);
}

TEST_CASE("run blocks: threads taking at once take every run exactly once", "[dem]") {
  std::mt19937 rng(7);
  const int threads = 4;
  for (int trial = 0; trial < 50; ++trial) {
    // Uneven blocks, some empty, so that most threads run out and take from others.
    std::vector<std::int64_t> bounds = {0};
    for (int t = 0; t < threads; ++t) bounds.push_back(bounds.back() + std::uniform_int_distribution<int>(0, 400)(rng));
    const std::int64_t runs = bounds.back();
    std::vector<int> times_taken(runs, 0), taker(runs, -1);
    RunBlocks blocks;
    blocks.reset(threads);
    int team = 0;
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
#pragma omp single
      team = omp_get_num_threads();
      blocks.set(t, bounds[t], bounds[t + 1]);
#pragma omp barrier
      for (std::int64_t r; (r = blocks.take(t)) >= 0;) {
#pragma omp atomic
        ++times_taken[r];
        taker[r] = t;
      }
    }
    REQUIRE(team == threads);  // (a smaller team would leave blocks unset, so never taken)
    CHECK(std::count(times_taken.begin(), times_taken.end(), 1) == runs);
    // A thread's own runs that it took itself form the front of its block, in order.
    for (int t = 0; t < threads; ++t) {
      std::int64_t r = bounds[t];
      while (r < bounds[t + 1] && taker[r] == t) ++r;
      for (std::int64_t q = r; q < bounds[t + 1]; ++q) CHECK(taker[q] != t);
    }
  }
}
