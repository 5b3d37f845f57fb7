#pragma once
// What `drumroll check` finds about a scenario before a run: the grains, the container, the step
// against the critical step, the run's length and cost. check_scenario() fills it; the command
// line prints it (print_check_report) and the Python module returns it, so both say the same.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace drumroll {

// The timed burst of steps behind the wall-time forecast.
struct CheckForecast {
  std::int64_t steps = 0;         // steps timed (after two that build the neighbour list)
  double seconds = 0;             // their wall time [s]
  int threads = 0;                // OpenMP threads they ran on
  double steps_per_second = 0;
  double particle_steps_per_second = 0;
  // A generated bed only (0 otherwise): the burst's rate with what contacts add to a step once the
  // bed has settled (src/run/settled_sample.hpp: a sample of its grains settled in a box, tiled to
  // the scene's count and timed held and spinning in place, against the grains held apart); the time loop's
  // rate. Settling (or a time loop that pours the bed) is counted at the burst's rate for the
  // fall and at this rate after.
  double packed_steps_per_second = 0;
  double fall_time = 0;            // the loose bed's highest grain falling to its lowest one's height [s]
  std::size_t sample_grains = 0;   // grains in the settled sample
  double sample_settle_time = 0;   // simulated time it settled for [s]
  double sample_seconds = 0;       // wall time its settling took [s]
  double pairs_per_grain = 0;      // pairs within bounding reach per grain of the settled sample, walls as grains
  double run_seconds = 0;         // the run's steps (settling included, at most) [s]
};

struct CheckReport {
  std::string file;                       // the scenario file
  std::size_t grains = 0;                 // as assembled (before a frozen fill joins the container)
  std::size_t spheres = 0, superquadrics = 0;
  double fill_mass = 0;                   // [kg]
  std::size_t stepped_grains = 0;         // grains the DEM steps (0 with a frozen fill)
  bool container = false;                 // a container rolls on a track
  std::string motion;                     // "free" or "prescribed" ("" without a container)
  double container_mass = 0;              // [kg], the container alone
  double container_inertia = 0;           // about its axis [kg m^2], empty
  double dt = 0, critical_dt = 0;         // [s]
  double contact_duration = 0;            // [s]
  double t_end = 0;                       // [s]
  std::int64_t steps = 0;                 // time-loop steps, round(t_end / dt)
  std::int64_t settle_steps = 0;          // settling steps at most (0: no settling)
  double settle_time = 0;                 // settling time at most [s] (particles.settle_time)
  double particle_steps = 0;              // grains x (steps + settle_steps)
  bool may_end_early = false;             // stop.end_run: the run ends when the container stops
  std::vector<std::string> notes;         // output intervals rounded to whole steps
  std::optional<CheckForecast> forecast;  // none with CheckOptions::burst_seconds = 0, or no grains
  bool unstable = false;                  // the burst went unstable
  std::string unstable_why;
  std::int64_t unstable_within_steps = 0;

  int exit_code() const { return unstable ? 3 : 0; }
};

// The lines `drumroll check` prints after the scene's own (what assemble_scene and the container
// motion log while they are built).
void print_check_report(std::ostream& out, const CheckReport& r);

// "1 h 5 min", "3 min 20 s", "4.5 s".
std::string duration_text(double seconds);

}  // namespace drumroll
