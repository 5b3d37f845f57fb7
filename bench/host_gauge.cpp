// How fast this machine's cores are right now, apart from any code of ours: on a shared VM the
// same build's steps/s halved within minutes while the hypervisor reported almost no steal
// (2026-12-20), so a slow benchmark needs a gauge of the host beside it.
//   core: a chain of dependent fused multiply-adds, one at a time on one thread. Each waits for
//         the last, so the time per link is the FMA latency (4 cycles on Zen 4) over the clock.
//         At the clock /proc/cpuinfo states it came to 2.8 cycles in a fast spell of the host
//         and 3.3-4.8 in slow ones (2026-12-20): the core's actual clock, which moved by 1.7x
//         within hours and decided the paper scene's speed (bench/README.md).
//   memory: one thread summing a 256 MB array eight times.
//   cache: a chain of dependent loads through 8 MB (below).
// Prints the three, and the cycles per link at the stated clock. Built as build/host_gauge.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The first "cpu MHz" of /proc/cpuinfo, 0 where there is none.
double stated_mhz() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("cpu MHz", 0) == 0) return std::stod(line.substr(line.find(':') + 1));
  return 0;
}

// The chain in a function of its own, so that the compiler keeps x in a vector register (in
// main, GCC 12 moved it through a general register every link, which adds to the latency), and
// opaque to it (noipa), so that the call is not moved out of the timed span.
[[gnu::noipa]] double fma_chain(double x, long links) {
  for (long i = 0; i < links; ++i) x = std::fma(x, 0.9999999, 1e-7);
  return x;
}

}  // namespace

int main() {
  constexpr long kLinks = 400'000'000;
  volatile double seed = 0.5;  // not known to the compiler: the chain cannot be folded away
  auto start = std::chrono::steady_clock::now();
  const double x = fma_chain(seed, kLinks);
  const double chain = seconds_since(start);

  std::vector<double> a(std::size_t(1) << 25, 1.0);  // 256 MB
  double lanes[8] = {};  // eight running sums: the adds do not wait on each other, the loads decide
  start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < 8; ++pass)
    for (std::size_t i = 0; i < a.size(); i += 8)
      for (int k = 0; k < 8; ++k) lanes[k] += a[i + k];
  const double stream = seconds_since(start);
  double sum = 0;
  for (double l : lanes) sum += l;

  // A pointer chase through 8 MB in random order: a quarter of this model's L3 (32 MB), so on an
  // unshared cache the links hit it (an L3 hit is ~50 cycles on Zen 4, ~15 ns). On 2026-12-20 it
  // took 58-186 ns a link, memory's latency rather than the L3's, but it did not follow the
  // scene's speed: 59 ns in a slow spell, 76 ns in a fast one.
  constexpr std::size_t kSlots = std::size_t(1) << 20;  // 8-byte slots, 8 MB
  std::vector<std::size_t> next(kSlots);
  {
    std::vector<std::size_t> order(kSlots);
    for (std::size_t i = 0; i < kSlots; ++i) order[i] = i;
    std::uint64_t r = 88172645463325252ull;  // xorshift: a fixed random cycle through all slots
    for (std::size_t i = kSlots - 1; i > 0; --i) {
      r ^= r << 13, r ^= r >> 7, r ^= r << 17;
      std::swap(order[i], order[r % (i + 1)]);
    }
    for (std::size_t i = 0; i < kSlots; ++i) next[order[i]] = order[(i + 1) % kSlots];
  }
  constexpr long kHops = 20'000'000;
  std::size_t at = 0;
  for (std::size_t i = 0; i < kSlots; ++i) at = next[at];  // once round: the pages are mapped and warm
  start = std::chrono::steady_clock::now();
  for (long h = 0; h < kHops; ++h) at = next[at];
  const double chase = seconds_since(start);

  const double mhz = stated_mhz();
  std::printf("core: %ld dependent FMAs in %.3f s = %.2f ns each", kLinks, chain, 1e9 * chain / kLinks);
  if (mhz > 0) std::printf(", %.1f cycles at the stated %.0f MHz", chain / kLinks * mhz * 1e6, mhz);
  std::printf("\nmemory: %.1f GB/s summing 256 MB on one thread\n", 8.0 * sizeof(double) * a.size() / stream / 1e9);
  std::printf("cache: %.1f ns per dependent load, chasing through 8 MB in random order\n", 1e9 * chase / kHops);
  return (x > 0 && sum > 0 && at < kSlots) ? 0 : 1;  // uses every result
}
