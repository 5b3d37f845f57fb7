#pragma once
// From a validated scenario to a ready-to-run DEM world: walls, grains (explicit, generated and
// settled, or loaded from a settled bed), contact laws and the time step.
#include <iosfwd>
#include <memory>
#include <optional>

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
  bool needs_settling = false;  // a generated bed that settle_bed() has not settled yet
};

// Builds the walls of the scenario (without the container).
std::vector<dem::Wall> build_walls(const Scenario& s);
// The container's DEM wall at a pose (analytic cylinder with caps, or its mesh).
dem::Wall build_container_wall(const Scenario& s, const dem::WallPose& pose);

// The scene at t = 0 before any step: walls, grains placed (explicit, generated, or loaded from a
// settled bed) and checked to be inside their walls, contact laws, the time step, and the world
// built on them. Makes every refusal of the scene that `run` makes before stepping (InputError);
// `drumroll check` is this and the container motion. A generated bed still needs settle_bed().
// With `resumed_grains` (a checkpoint's), those grains are used as they are and the world is left
// uninitialised: the caller restores its state (World::restore_state) before stepping.
Scene assemble_scene(const Scenario& s, const std::optional<dem::WallPose>& container_pose, std::ostream& log,
                     const dem::Particles* resumed_grains = nullptr);

// assemble_scene() and settle_bed(): the scene ready for its first step (tests, tools).
Scene build_scene(const Scenario& s, const std::optional<dem::WallPose>& container_pose, std::ostream& log);

}  // namespace drumroll
