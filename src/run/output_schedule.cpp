#include "run/output_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

// A rounding by less than this fraction is not worth a note: seconds written in decimal are
// rarely an exact multiple of a computed step (the summary records every interval as used).
constexpr double kRoundingNoted = 1e-4;

// More steps than any run can take (1e13 steps at 1e5 steps/s is three years): a t_end this
// long is a typo, and beyond 9e18 the step count would overflow.
constexpr double kMaxSteps = 1e13;

}  // namespace

OutputSchedule output_schedule(const Scenario& s, double dt) {
  OutputSchedule o;
  auto steps = [&](const std::string& key, double seconds, std::int64_t at_least) -> std::int64_t {
    if (seconds <= 0) return 0;
    // An interval beyond the run never comes: held at one step past its end, clear of overflow.
    const double exact = key == "simulation.t_end" ? seconds / dt : std::min(seconds / dt, static_cast<double>(o.total_steps) + 1);
    const std::int64_t n = std::max<std::int64_t>(at_least, std::llround(exact));
    const double actual = static_cast<double>(n) * dt;
    const bool beyond_run = key != "simulation.t_end" && seconds / dt > static_cast<double>(o.total_steps);
    if (!beyond_run && std::abs(actual - seconds) > kRoundingNoted * seconds)
      o.notes.push_back(s.file + ": key '" + key + "' = " + number_text(seconds) + " s is " +
                        number_text(seconds / dt) + " steps of " + number_text(dt) + " s: rounded to " +
                        std::to_string(n) + " steps = " + number_text(actual) + " s");
    return n;
  };
  if (!(s.simulation.t_end / dt <= kMaxSteps))
    throw_key_error(s.file, "simulation.t_end", number_text(s.simulation.t_end),
                    "is " + number_text(s.simulation.t_end / dt) + " steps of " + number_text(dt) + " s, more than " +
                        number_text(kMaxSteps) + " (years of computing): shorten the run or enlarge the step");
  o.total_steps = steps("simulation.t_end", s.simulation.t_end, 1);
  o.series_every = steps("output.series_every", s.output.series_every, 1);
  o.snapshot_every = steps("output.snapshot_every", s.output.snapshot_every, 1);
  o.checkpoint_every = steps("output.checkpoint_every", s.output.checkpoint_every, 1);
  return o;
}

}  // namespace drumroll
