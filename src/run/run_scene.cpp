#include "run/run_scene.hpp"

#include <ostream>

#include "coupling/motion_factory.hpp"
#include "run/settling.hpp"

namespace drumroll {

RunScene prepare_scene(const Scenario& s, const SceneStart& start, std::ostream& log) {
  RunScene r;
  const auto pose = coupling::initial_container_pose(s);
  if (start.checkpoint) {
    const dem::Particles grains = dem::restore_particles(*start.checkpoint);
    r.scene = assemble_scene(s, pose, log, &grains);
  } else {
    r.scene = assemble_scene(s, pose, log);
    if (start.settle) {
      const dem::World& world = *r.scene.world;
      std::function<bool()> interrupted;
      if (start.interrupted) interrupted = [&] { return start.interrupted(world); };
      settle_bed(s, r.scene, log, interrupted);
    }
  }
  dem::World& world = *r.scene.world;
  const dem::Particles& p = world.particles();
  r.fill.grains = p.size();
  for (std::size_t i = 0; i < p.size(); ++i)
    r.fill.spheres += p.props.shape[i] == dem::ShapeKind::Sphere, r.fill.mass += p.props.mass[i];
  r.motion = coupling::make_container_motion(s, world, r.scene.container_wall, log);
  r.schedule = output_schedule(s, world.dt());
  return r;
}

}  // namespace drumroll
