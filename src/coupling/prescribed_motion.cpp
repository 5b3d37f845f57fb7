#include "coupling/prescribed_motion.hpp"

#include <cmath>

namespace drumroll::coupling {

PrescribedMotion::PrescribedMotion(KinematicsTrace trace, dem::World& world, int container_wall, double mass,
                                   double inertia)
    : trace_(std::move(trace)), wall_(container_wall), mass_(mass), inertia_(inertia), gravity_(world.settings().gravity) {
  const dem::Wall& w = world.walls()[wall_];
  start_ = w.pose.origin;
  start_angle_ = 2.0 * std::atan2(w.pose.orientation.z(), w.pose.orientation.w());
  place(world, 0.0);
  e0_ = sample().kinetic + sample().potential;
}

void PrescribedMotion::place(dem::World& world, double t) {
  const KinematicsAt k = trace_.at(t);
  dem::Wall& w = world.walls()[wall_];
  w.pose.origin = start_ + Vec3(k.dx, k.dy, 0);
  w.pose.orientation = Quat(Eigen::AngleAxisd(start_angle_ + k.dangle, Vec3::UnitZ()));
  w.twist.velocity = Vec3(k.vx, k.vy, 0);
  w.twist.angular_velocity = Vec3(0, 0, k.omega);
  w.torque_reference = w.pose.origin;
  t_ = t;
}

void PrescribedMotion::before_step(dem::World& world) { place(world, world.time() + world.dt()); }

void PrescribedMotion::after_step(const dem::World& world) {
  // Power of the grains' load on the moving container: F . V + T . Omega (torque about the axis).
  const dem::Wall& w = world.walls()[wall_];
  work_on_container_ += (w.force.dot(w.twist.velocity) + w.torque.dot(w.twist.angular_velocity)) * world.dt();
}

ContainerSample PrescribedMotion::sample() const {
  const KinematicsAt k = trace_.at(t_);
  ContainerSample c;
  c.x = start_.x() + k.dx, c.y = start_.y() + k.dy, c.angle = start_angle_ + k.dangle;
  c.vx = k.vx, c.vy = k.vy, c.omega = k.omega;
  // The imposed motion's energy (axis taken as the centre of mass), for the system balance: the
  // driver supplies the container's energy change and the work it does on the grains.
  c.kinetic = 0.5 * mass_ * (k.vx * k.vx + k.vy * k.vy) + 0.5 * inertia_ * k.omega * k.omega;
  c.potential = -mass_ * gravity_.dot(Vec3(c.x, c.y, 0));
  c.work_on_container = work_on_container_;
  c.work_by_driver = (c.kinetic + c.potential - e0_) - work_on_container_;
  return c;
}

void PrescribedMotion::save_state(restart::StateArchive& a) const {
  a.put("prescribed.t", t_);
  a.put("prescribed.work_on_container", work_on_container_);
}

void PrescribedMotion::restore_state(const restart::StateArchive& a) {
  // The wall's pose and twist came back with the world; the trace gives everything else.
  t_ = a.real("prescribed.t");
  work_on_container_ = a.real("prescribed.work_on_container");
}

}  // namespace drumroll::coupling
