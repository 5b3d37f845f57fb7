#pragma once
// The container follows a kinematics trace exactly, as in the paper: the grains cannot push it
// back. Bullet is not stepped; the work the container does on the grains is the ledger's
// work_walls, and the driver supplies it.
#include "coupling/container_motion.hpp"
#include "coupling/kinematics_trace.hpp"

namespace drumroll::coupling {

class PrescribedMotion : public ContainerMotion {
 public:
  PrescribedMotion(KinematicsTrace trace, dem::World& world, int container_wall, double mass, double inertia);
  void before_step(dem::World& world) override;
  void after_step(const dem::World& world) override;
  ContainerSample sample() const override;
  std::string mode() const override { return "prescribed"; }
  double mass() const override { return mass_; }
  double inertia() const override { return inertia_; }
  void save_state(restart::StateArchive& a) const override;
  void restore_state(const restart::StateArchive& a) override;
  std::string end_reason() const override { return {}; }

 private:
  void place(dem::World& world, double t);

  KinematicsTrace trace_;
  int wall_;
  Vec3 start_ = Vec3::Zero();
  double start_angle_ = 0;
  double mass_, inertia_;
  Vec3 gravity_;
  double t_ = 0;
  double work_on_container_ = 0;  // by the grains
  double e0_ = 0;
};

}  // namespace drumroll::coupling
