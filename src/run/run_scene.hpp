#pragma once
// A run's scene ready for its first step: the DEM scene (scene.hpp), its bed settled, the
// container motion coupled to it, and the output schedule resolved on its time step.
// `drumroll check` prepares it without settling; `run` with settling, or from a checkpoint.
#include <functional>
#include <iosfwd>
#include <memory>

#include "coupling/container_motion.hpp"
#include "restart/state_archive.hpp"
#include "run/output_schedule.hpp"
#include "run/scene.hpp"

namespace drumroll {

// The grains of the scene once settled, before the container motion is coupled (a frozen fill
// then leaves the DEM world for the container body).
struct FillCount {
  std::size_t grains = 0, spheres = 0;
  double mass = 0;  // [kg]
};

struct RunScene {
  Scene scene;
  FillCount fill;
  std::unique_ptr<coupling::ContainerMotion> motion;  // nullptr without a container
  OutputSchedule schedule;
};

struct SceneStart {
  // A checkpoint's state: its grains replace the scenario's, and the world is left for the caller
  // to restore (World::restore_state) before stepping.
  const restart::StateArchive* checkpoint = nullptr;
  bool settle = true;                  // settle a generated bed (settle_bed)
  std::function<bool(const dem::World&)> interrupted;  // polled while settling (SettlingInterrupted)
};

// Throws InputError for every refusal of the scene `run` makes before its first step.
RunScene prepare_scene(const Scenario& s, const SceneStart& start, std::ostream& log);

}  // namespace drumroll
