#pragma once
// From a validated scenario to a ready-to-run DEM world: walls, grains (explicit, generated and
// settled, or loaded from a settled bed), contact laws and the time step.
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>

#include "dem/time_step.hpp"
#include "dem/world.hpp"
#include "scenario/population.hpp"
#include "scenario/scenario.hpp"

namespace drumroll {

struct SettlingInfo {
  double time = 0;          // simulated settling time [s]
  std::int64_t steps = 0;
  double rms_speed = 0;     // at the end of settling [m/s]
  double wall_time = 0;     // [s]
};

struct Scene {
  std::unique_ptr<dem::World> world;
  dem::StepLimits limits;
  double dt = 0;
  std::optional<PopulationInfo> population;
  std::optional<SettlingInfo> settling;
  int container_wall = -1;  // index of the container's wall in the world, -1 if none
};

// Builds the walls of the scenario (without the container).
std::vector<dem::Wall> build_walls(const Scenario& s);
// The container's DEM wall at a pose (analytic cylinder with caps, or its mesh).
dem::Wall build_container_wall(const Scenario& s, const dem::WallPose& pose);

// Everything up to t = 0: grains placed and settled inside a container held at `container_pose`
// (when the scenario has a container). Progress of the settling goes to `log`.
// With `resumed_grains` (a checkpoint's), those grains are used as they are and the world is left
// uninitialised: the caller restores its state (World::restore_state) before stepping.
// Settling polls `interrupted` and throws SettlingInterrupted once it returns true.
Scene build_scene(const Scenario& s, const std::optional<dem::WallPose>& container_pose, std::ostream& log,
                  const dem::Particles* resumed_grains = nullptr, const std::function<bool()>& interrupted = {});

// Settling was interrupted at simulated time `time`: there is no state worth keeping (the time
// loop, and with it checkpointing, has not begun).
struct SettlingInterrupted : std::runtime_error {
  double time;
  explicit SettlingInterrupted(double t) : std::runtime_error("interrupted while settling"), time(t) {}
};

}  // namespace drumroll
