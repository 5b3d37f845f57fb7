// The host's steal share, read from /proc/stat's cpu line (run/host_steal.hpp).
#include <catch2/catch.hpp>

#include "run/host_steal.hpp"

using namespace drumroll;

TEST_CASE("cpu ticks: steal and the total of user to steal from /proc/stat's first line", "[run]") {
  // user nice system idle iowait irq softirq steal guest guest_nice
  const auto t = parse_cpu_ticks("cpu  100 5 20 800 10 1 4 60 30 0\ncpu0 50 2 10 400 5 0 2 30 15 0\n");
  REQUIRE(t);
  CHECK(t->steal == 60);
  CHECK(t->total == 100 + 5 + 20 + 800 + 10 + 1 + 4 + 60);  // guest time is inside user
}

TEST_CASE("cpu ticks: a line without steal accounting or not the total line gives nothing", "[run]") {
  CHECK_FALSE(parse_cpu_ticks("cpu  100 5 20 800 10 1 4\n"));  // seven counts: no steal field
  CHECK_FALSE(parse_cpu_ticks("cpu0 100 5 20 800 10 1 4 60\n"));
  CHECK_FALSE(parse_cpu_ticks("cpu  100 5 x 800 10 1 4 60\n"));
  CHECK_FALSE(parse_cpu_ticks(""));
}

TEST_CASE("steal share: stolen ticks over all ticks between two readings", "[run]") {
  const CpuTicks a{60, 1000}, b{360, 2000};
  REQUIRE(steal_share(a, b));
  CHECK(*steal_share(a, b) == Approx(0.3).epsilon(1e-12));
  CHECK_FALSE(steal_share(a, a));  // no tick passed
  CHECK_FALSE(steal_share(std::nullopt, b));  // a reading missing (no /proc/stat)
}

TEST_CASE("cpu ticks: this machine's /proc/stat, where there is one, counts forward", "[run]") {
  const auto before = read_cpu_ticks();
  if (!before) return;  // not Linux: nothing to read, which the run reports as unknown
  volatile double x = 0;
  for (int i = 0; i < 20000000; ++i) x = x + 1e-9;
  const auto after = read_cpu_ticks();
  REQUIRE(after);
  CHECK(after->total >= before->total);
  CHECK(after->steal >= before->steal);
}
