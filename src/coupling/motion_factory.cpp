#include "coupling/motion_factory.hpp"

#include "scenario/input_error.hpp"

namespace drumroll::coupling {

std::optional<dem::WallPose> initial_container_pose(const Scenario& s) {
  if (!s.container.present) return std::nullopt;
  throw InputError(s.file + ": [container] is not available in this build");
}

std::unique_ptr<ContainerMotion> make_container_motion(const Scenario& s, dem::World&, int, std::ostream&) {
  if (!s.container.present) return nullptr;
  throw InputError(s.file + ": [container] is not available in this build");
}

}  // namespace drumroll::coupling
