// Output intervals become whole steps; a rounding that moves an interval is said, not hidden.
#include <catch2/catch.hpp>

#include "run/output_schedule.hpp"
#include "scenario/input_error.hpp"

using namespace drumroll;
using Catch::Matchers::Contains;

TEST_CASE("output intervals are whole steps and a rounding that moves one is noted", "[run]") {
  Scenario s;
  s.file = "o.toml";
  s.simulation.t_end = 0.01;
  s.output.series_every = 1e-3;
  s.output.snapshot_every = 2.5e-4;  // 2.5 steps of 1e-4 s
  s.output.checkpoint_every = 0;
  const OutputSchedule o = output_schedule(s, 1e-4);
  CHECK(o.total_steps == 100);
  CHECK(o.series_every == 10);
  CHECK(o.snapshot_every == 3);  // llround(2.5) rounds half away from zero
  CHECK(o.checkpoint_every == 0);
  REQUIRE(o.notes.size() == 1);
  CHECK_THAT(o.notes[0], Contains("o.toml") && Contains("output.snapshot_every") && Contains("3 steps") &&
                             Contains("0.0003 s"));
}

TEST_CASE("an interval shorter than the step is one step, and says so", "[run]") {
  Scenario s;
  s.simulation.t_end = 1e-3;
  s.output.series_every = 1e-6;
  const OutputSchedule o = output_schedule(s, 1e-5);
  CHECK(o.series_every == 1);
  REQUIRE(o.notes.size() == 1);
  CHECK_THAT(o.notes[0], Contains("output.series_every") && Contains("1 steps"));
}

TEST_CASE("a run of more steps than any machine takes is refused, and an interval beyond the run never comes", "[run]") {
  Scenario s;
  s.file = "long.toml";
  s.simulation.t_end = 1e308;
  try {
    output_schedule(s, 1e-5);
    FAIL("accepted a t_end of 1e308 s");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("long.toml") && Contains("simulation.t_end") && Contains("1e+308"));
  }
  s.simulation.t_end = 1.0;
  s.output.checkpoint_every = 1e308;
  s.output.snapshot_every = 10.0;
  const OutputSchedule o = output_schedule(s, 1e-3);
  CHECK(o.total_steps == 1000);
  CHECK(o.checkpoint_every == 1001);  // not an overflowed llround
  CHECK(o.snapshot_every == 1001);
  CHECK(o.notes.empty());  // nothing a user would see moves
}
