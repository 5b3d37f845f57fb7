#pragma once
// Fully dynamic container: Bullet rolls it under gravity, ramp and floor contacts and the loads of
// the grains; the DEM sees the container's wall move with it. Staggered explicit exchange: the
// wall loads of DEM step n drive the Bullet step to t(n+1), whose pose and twist the wall takes
// for the next DEM force evaluation. With sub-cycling (M > 1) Bullet steps every M DEM steps with
// the loads averaged over them, and the wall follows the Bullet motion linearly in between.
#include <memory>

#include "coupling/container_motion.hpp"
#include "rigid/ramp_world.hpp"

namespace drumroll::coupling {

class FreeRolling : public ContainerMotion {
 public:
  FreeRolling(const rigid::RampGeometry& ramp, const rigid::ContainerBody& body, dem::World& world,
              int container_wall, int substeps, double empty_mass, double empty_inertia);
  void before_step(dem::World& world) override;
  void after_step(const dem::World& world) override;
  ContainerSample sample() const override;
  std::string mode() const override { return "free"; }
  double mass() const override { return empty_mass_; }
  double inertia() const override { return empty_inertia_; }
  void save_state(restart::StateArchive& a) const override;
  void restore_state(const restart::StateArchive& a) override;
  std::string end_reason() const override;

  // Total impulse the container received from the grains (for the action-reaction test) [N s].
  const Vec3& impulse_from_grains() const { return impulse_; }
  const rigid::RampWorld& rigid() const { return *rigid_; }

 private:
  void set_wall(dem::World& world, double fraction) const;

  rigid::RampGeometry ramp_;
  std::unique_ptr<rigid::RampWorld> rigid_;
  int wall_;
  int substeps_;
  double dt_;
  Vec3 gravity_;
  double empty_mass_, empty_inertia_;
  rigid::RigidState before_, after_;  // Bullet states at the start and end of the current block
  int in_block_ = 0;                  // DEM steps taken in the current block
  Vec3 load_force_ = Vec3::Zero(), load_torque_ = Vec3::Zero();  // summed over the block
  int loads_ = 0;
  Vec3 impulse_ = Vec3::Zero();
  double dissipated_rigid_ = 0, work_on_container_ = 0;
  double fraction_ = 0;  // where the DEM is inside the block
};

}  // namespace drumroll::coupling
