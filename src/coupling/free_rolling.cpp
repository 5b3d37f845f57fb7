#include "coupling/free_rolling.hpp"

#include <cmath>
#include <sstream>

namespace drumroll::coupling {

namespace {
Quat about_z(double a) { return Quat(Eigen::AngleAxisd(a, Vec3::UnitZ())); }
double energy(const rigid::ContainerBody& b, const rigid::RigidState& s, const Vec3& g) {
  return 0.5 * b.mass * s.com_velocity.squaredNorm() + 0.5 * b.inertia * s.omega * s.omega - b.mass * g.dot(s.com);
}
}  // namespace

FreeRolling::FreeRolling(const rigid::RampGeometry& ramp, const rigid::ContainerBody& body, dem::World& world,
                         int container_wall, int substeps, double empty_mass, double empty_inertia)
    : ramp_(ramp), wall_(container_wall), substeps_(substeps), dt_(world.dt()), gravity_(world.settings().gravity),
      empty_mass_(empty_mass),
      empty_inertia_(empty_inertia) {
  const dem::Wall& w = world.walls()[wall_];
  const double angle = 2.0 * std::atan2(w.pose.orientation.z(), w.pose.orientation.w());
  rigid_ = std::make_unique<rigid::RampWorld>(ramp, body, world.settings().gravity, substeps * dt_, w.pose.origin, angle);
  before_ = after_ = rigid_->state();
  // The grains' loads on the resting container at t = 0 drive the first Bullet step.
  load_force_ = w.force, load_torque_ = w.torque;
  loads_ = 1;
  in_block_ = substeps_;  // the first DEM step starts a block
  set_wall(world, 0.0);
}

void FreeRolling::set_wall(dem::World& world, double s) const {
  // Linear in time between the Bullet states at the block's ends; the twist is the block's
  // (constant) velocity, consistent with Bullet's semi-implicit update x' = x + v' dt.
  dem::Wall& w = world.walls()[wall_];
  const Vec3 axis = before_.axis + s * (after_.axis - before_.axis);
  const double angle = before_.angle + s * (after_.angle - before_.angle);
  w.pose.origin = axis;
  w.pose.orientation = about_z(angle);
  w.twist.velocity = after_.axis_velocity();
  w.twist.angular_velocity = Vec3(0, 0, after_.omega);
  w.torque_reference = before_.com + s * (after_.com - before_.com);
}

void FreeRolling::before_step(dem::World& world) {
  if (in_block_ == substeps_) {
    // Bullet takes the next block with the grains' mean load over the previous one.
    const Vec3 F = load_force_ / loads_, T = load_torque_ / loads_;
    const Vec3& g = gravity_;
    before_ = after_;
    const double e0 = energy(rigid_->body(), before_, g);
    rigid_->step(F, T);
    after_ = rigid_->state();
    const double h = rigid_->step_size();
    // Work of the grains' load over the Bullet step (mean velocities), and what Bullet's own
    // contacts took: the container's energy balance over the step.
    const double work = F.dot(0.5 * (before_.com_velocity + after_.com_velocity)) * h +
                        T.z() * 0.5 * (before_.omega + after_.omega) * h;
    dissipated_rigid_ += e0 + work - energy(rigid_->body(), after_, g);
    work_on_container_ += work;
    impulse_ += F * h;
    load_force_ = load_torque_ = Vec3::Zero();
    loads_ = 0;
    in_block_ = 0;
  }
  ++in_block_;
  fraction_ = static_cast<double>(in_block_) / substeps_;
  set_wall(world, fraction_);
}

void FreeRolling::after_step(const dem::World& world) {
  const dem::Wall& w = world.walls()[wall_];
  load_force_ += w.force;
  load_torque_ += w.torque;
  ++loads_;
}

ContainerSample FreeRolling::sample() const {
  ContainerSample c;
  const double s = fraction_;
  const Vec3 axis = before_.axis + s * (after_.axis - before_.axis);
  const Vec3 com = before_.com + s * (after_.com - before_.com);
  const Vec3 v = after_.axis_velocity();
  c.x = axis.x(), c.y = axis.y();
  c.angle = before_.angle + s * (after_.angle - before_.angle);
  c.vx = v.x(), c.vy = v.y(), c.omega = after_.omega;
  const rigid::ContainerBody& b = rigid_->body();
  c.kinetic = 0.5 * b.mass * after_.com_velocity.squaredNorm() + 0.5 * b.inertia * after_.omega * after_.omega;
  c.potential = -b.mass * gravity_.dot(com);
  c.dissipated_rigid = dissipated_rigid_;
  c.work_on_container = work_on_container_;
  return c;
}

std::string FreeRolling::end_reason() const {
  if (after_.axis.x() > ramp_.floor_length) {
    std::ostringstream o;
    o << "the container rolled off the end of the floor (floor.length = " << ramp_.floor_length << " m)";
    return o.str();
  }
  return {};
}

}  // namespace drumroll::coupling
