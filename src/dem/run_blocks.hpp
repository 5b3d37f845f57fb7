#pragma once
// Work sharing for the contact pass's runs of slabs (slab_schedule.hpp): each thread owns a block of
// consecutive runs and takes them from the front, in order (its grains stay in its core's cache);
// a thread whose block is empty takes the other blocks' runs from their backs. The blocks are
// sized on the runs' costs at the last step, so taking from others is only the remainder that a
// cost estimate cannot foresee (a core slowed by its neighbours on the host, a run costlier than
// last step). Lock-free: a block's front and end are one 64-bit word, changed by compare-and-swap.
#include <atomic>
#include <cstdint>
#include <memory>

namespace drumroll::dem {

class RunBlocks {
 public:
  // Outside the parallel region: room for `threads` blocks, all empty.
  void reset(int threads) {
    if (threads > capacity_) {
      blocks_ = std::make_unique<Block[]>(threads);
      capacity_ = threads;
    }
    count_ = threads;
    for (int t = 0; t < count_; ++t) blocks_[t].range.store(0, std::memory_order_relaxed);
  }
  // Thread t's block: the runs [first, end). All threads set theirs before any takes a run.
  void set(int t, std::int64_t first, std::int64_t end) {
    blocks_[t].range.store(pack(first, end), std::memory_order_relaxed);
  }
  // The next run of thread t's own block, else the last run left in another block; -1 once all
  // are empty.
  std::int64_t take(int t) {
    const std::int64_t own = take_from(blocks_[t], true);
    if (own >= 0) return own;
    for (int k = 1; k < count_; ++k) {
      const std::int64_t other = take_from(blocks_[(t + k) % count_], false);
      if (other >= 0) return other;
    }
    return -1;
  }

 private:
  struct alignas(64) Block {
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(std::int64_t first, std::int64_t end) {
    return static_cast<std::uint64_t>(first) | (static_cast<std::uint64_t>(end) << 32);
  }
  static std::int64_t take_from(Block& b, bool front) {
    std::uint64_t range = b.range.load(std::memory_order_relaxed);
    for (;;) {
      const std::int64_t first = static_cast<std::int64_t>(range & 0xffffffffu);
      const std::int64_t end = static_cast<std::int64_t>(range >> 32);
      if (first >= end) return -1;
      const std::uint64_t next = front ? pack(first + 1, end) : pack(first, end - 1);
      if (b.range.compare_exchange_weak(range, next, std::memory_order_relaxed)) return front ? first : end - 1;
    }
  }

  std::unique_ptr<Block[]> blocks_;
  int capacity_ = 0, count_ = 0;
};

}  // namespace drumroll::dem
