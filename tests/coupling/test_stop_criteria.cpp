// The container log's two stop criteria on synthetic motions with known answers: the speed
// criterion (speed and spin below thresholds for the hold time) and the rocking criterion (the
// position stays within +-amplitude for a window), and the rocking state across a checkpoint.
#include <catch2/catch.hpp>
#include <cmath>

#include "coupling/container_log.hpp"
#include "dem/math.hpp"

using namespace drumroll;
using coupling::ContainerLog;
using coupling::ContainerSample;

namespace {
constexpr double kDt = 1e-4;

// Rolls at 1 m/s for 1 s, then rocks about x = 1 m with amplitude `swing` and period 0.2 s
// (peak speed 2 pi swing / 0.2: above the speed threshold for any swing above 0.2 mm).
ContainerSample rocking_motion(double t, double swing) {
  ContainerSample c;
  if (t < 1.0) {
    c.x = t, c.vx = 1.0;
  } else {
    const double w = 2 * kPi / 0.2;
    c.x = 1.0 + swing * std::sin(w * (t - 1.0));
    c.vx = swing * w * std::cos(w * (t - 1.0));
  }
  c.omega = -c.vx / 0.04;
  return c;
}

StopDef rocking_stop(double amplitude) {
  StopDef s;
  s.amplitude = amplitude, s.window = 0.5;
  return s;
}

void run_until(ContainerLog& log, double& t, double t_end, double swing) {
  for (; t < t_end - 0.5 * kDt; t += kDt) log.record(t, rocking_motion(t, swing));
}
}  // namespace

TEST_CASE("a rocking container stops by the rocking criterion at the start of its first quiet window", "[coupling]") {
  const double band = 5e-3, swing = 4e-3;
  ContainerLog log(nullptr, rocking_stop(band), kDt);
  double t = 0;
  run_until(log, t, 3.0, swing);
  REQUIRE(log.stopped());
  // The band (2 x 5 mm) first holds a whole window when its lower edge is the rolling container
  // 2 band - swing = 6 mm before the rocking starts, its upper edge the swing's crest at 1.004 m.
  const double entry = 1.0 - (2 * band - swing);
  CHECK(*log.stop_time() == Approx(entry).margin(2 * ContainerLog::kRockingInterval));
  CHECK(*log.stopping_distance() == Approx(0.5 * (entry + 1.0 + swing)).margin(1e-3));
  CHECK(*log.rocking_amplitude() <= band);
  CHECK(*log.rocking_amplitude() >= swing);
}

TEST_CASE("a swing wider than the band, or no band at all, does not stop; the speed criterion still does", "[coupling]") {
  double t = 0;
  ContainerLog wide(nullptr, rocking_stop(3e-3), kDt);
  run_until(wide, t, 3.0, 4e-3);
  CHECK_FALSE(wide.stopped());
  t = 0;
  ContainerLog off(nullptr, StopDef{}, kDt);
  run_until(off, t, 3.0, 4e-3);
  CHECK_FALSE(off.stopped());
  // Coming to rest at x = 1 m after 1 s: the speed criterion stops it, with no rocking amplitude.
  t = 0;
  ContainerLog still(nullptr, rocking_stop(5e-3), kDt);
  run_until(still, t, 3.0, 0.0);
  REQUIRE(still.stopped());
  CHECK(*still.stop_time() == Approx(1.0).margin(2 * kDt));
  CHECK(*still.stopping_distance() == Approx(1.0).margin(1e-9));
  CHECK_FALSE(still.rocking_amplitude());
}

TEST_CASE("the speed criterion reports where the container was when it came to rest, not after the hold", "[coupling]") {
  // Rolls at 1 m/s to x = 1 m at t = 1 s, then creeps on at 4 mm/s (below the 5 mm/s threshold):
  // stopped at t = 1 s, x = 1 m; by the end of the 50 ms hold it has crept 0.2 mm further.
  const double creep = 4e-3;
  ContainerLog log(nullptr, StopDef{}, kDt);
  for (double t = 0; t < 2.0 - 0.5 * kDt; t += kDt) {
    ContainerSample c;
    c.vx = t < 1.0 ? 1.0 : creep;
    c.x = t < 1.0 ? t : 1.0 + creep * (t - 1.0);
    c.omega = -c.vx / 0.04;
    log.record(t, c);
  }
  REQUIRE(log.stopped());
  CHECK(*log.stop_time() == Approx(1.0).margin(1.5 * kDt));
  CHECK(*log.stopping_distance() == Approx(1.0).margin(1.5 * kDt * creep));
}

TEST_CASE("the rocking criterion continues across a checkpoint exactly", "[coupling]") {
  double t = 0;
  ContainerLog whole(nullptr, rocking_stop(5e-3), kDt);
  run_until(whole, t, 3.0, 4e-3);
  // Stopped and saved half-way through the first quiet window, restored into a fresh log.
  t = 0;
  ContainerLog first(nullptr, rocking_stop(5e-3), kDt);
  run_until(first, t, 1.2, 4e-3);
  REQUIRE_FALSE(first.stopped());
  restart::StateArchive a;
  first.save_state(a);
  ContainerLog second(nullptr, rocking_stop(5e-3), kDt);
  second.restore_state(a);
  run_until(second, t, 3.0, 4e-3);
  REQUIRE(second.stopped());
  CHECK(*second.stop_time() == *whole.stop_time());
  CHECK(*second.stopping_distance() == *whole.stopping_distance());
  CHECK(*second.rocking_amplitude() == *whole.rocking_amplitude());
}
