#pragma once
// `drumroll check`: everything `run` does before its first step (the scene assembled, the
// container motion built, every refusal made), nothing written, and what the run will cost.
#include <iosfwd>

#include "scenario/scenario.hpp"

namespace drumroll {

struct CheckOptions {
  // Wall-clock length of the timed burst of steps behind the cost forecast; 0 = no forecast.
  double burst_seconds = 0.5;
};

// Throws InputError as `run` would; returns the exit code (0, or 3 if the burst went unstable).
int check_scenario(const Scenario& s, const CheckOptions& options, std::ostream& out);

}  // namespace drumroll
