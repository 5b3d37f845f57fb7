#pragma once
// How the container moves during a run. The DEM core sees only the container's wall (pose and
// twist in, force and torque out); implementations decide where the pose comes from: the Bullet
// rigid body (free rolling), a kinematics trace (prescribed), or nowhere (a fixed container).
#include <string>
#include <vector>

#include "dem/world.hpp"
#include "restart/state_archive.hpp"

namespace drumroll::coupling {

struct ContainerSample {
  double x = 0, y = 0, angle = 0;       // axis position [m], rotation about z [rad]
  double vx = 0, vy = 0, omega = 0;     // [m/s], [rad/s]
  double kinetic = 0, potential = 0;    // container energy [J] (potential from the floor)
  double dissipated_rigid = 0;          // lost in the container's own contacts (ramp, floor) [J]
  double work_on_container = 0;         // work the grains did on the container [J]
  double work_by_driver = 0;            // work done by whatever imposes a prescribed motion [J]
};

class ContainerMotion {
 public:
  virtual ~ContainerMotion() = default;
  // Moves the container's DEM wall to its pose and twist at t + dt, before the DEM step.
  virtual void before_step(dem::World& world) = 0;
  // Hands the wall loads of the finished DEM step to the container.
  virtual void after_step(const dem::World& world) = 0;
  virtual ContainerSample sample() const = 0;
  virtual std::string mode() const = 0;
  virtual double mass() const = 0;     // [kg], the container alone
  virtual double inertia() const = 0;  // about its axis [kg m^2]
  // Non-empty once the run cannot go on (the container left the floor, the trace ended).
  virtual std::string end_reason() const { return {}; }
  // Checkpoints: the motion's own state. restore_state() is called after World::restore_state().
  virtual void save_state(restart::StateArchive& a) const = 0;
  virtual void restore_state(const restart::StateArchive& a) = 0;
};

}  // namespace drumroll::coupling
