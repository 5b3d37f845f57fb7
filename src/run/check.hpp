#pragma once
// `drumroll check`: everything `run` does before its first step (the scene assembled, the
// container motion built, every refusal made), nothing written, and what the run will cost.
#include <iosfwd>

#include "run/check_report.hpp"
#include "scenario/scenario.hpp"

namespace drumroll {

struct CheckOptions {
  // Wall-clock length of the timed burst of steps behind the cost forecast; 0 = no forecast.
  double burst_seconds = 0.5;
};

// Throws InputError as `run` would. `log` receives what the scene says while it is assembled
// (the grains generated, the step, the container); the report holds the rest.
CheckReport check_scenario(const Scenario& s, const CheckOptions& options, std::ostream& log);

}  // namespace drumroll
