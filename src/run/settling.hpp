#pragma once
// Settling a generated bed before t = 0: the grains fall into the container held at its release
// pose until they rest, then the clock and the energy ledger restart.
#include <functional>
#include <iosfwd>
#include <stdexcept>

#include "run/scene.hpp"

namespace drumroll {

// The grains' root-mean-square speed [m/s]: a bed has settled once it is below particles.settle_speed.
double rms_speed(const dem::Particles& p);

// Steps the scene's world until its rms grain speed is below particles.settle_speed (after at
// least 0.05 s) or particles.settle_time, when the scene needs settling (Scene::needs_settling);
// records SettlingInfo in the scene and writes the bed to particles.save_settled if asked.
// Polls `interrupted` and throws SettlingInterrupted once it returns true.
void settle_bed(const Scenario& s, Scene& scene, std::ostream& log, const std::function<bool()>& interrupted = {});

// Settling was interrupted at simulated time `time`: there is no state worth keeping (the time
// loop, and with it checkpointing, has not begun).
struct SettlingInterrupted : std::runtime_error {
  double time;
  explicit SettlingInterrupted(double t) : std::runtime_error("interrupted while settling"), time(t) {}
};

}  // namespace drumroll
