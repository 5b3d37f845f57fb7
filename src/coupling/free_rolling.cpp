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

namespace {
void put_rigid(restart::StateArchive& a, const std::string& k, const rigid::RigidState& s) {
  a.put(k + ".axis", s.axis), a.put(k + ".com", s.com), a.put(k + ".com_velocity", s.com_velocity);
  a.put(k + ".angle", s.angle), a.put(k + ".omega", s.omega);
}
rigid::RigidState get_rigid(const restart::StateArchive& a, const std::string& k) {
  rigid::RigidState s;
  s.axis = a.vec3(k + ".axis"), s.com = a.vec3(k + ".com"), s.com_velocity = a.vec3(k + ".com_velocity");
  s.angle = a.real(k + ".angle"), s.omega = a.real(k + ".omega");
  return s;
}
}  // namespace

void FreeRolling::save_state(restart::StateArchive& a) const {
  const rigid::RampWorld::BodyState b = rigid_->body_state();
  std::vector<double> basis(b.basis.data(), b.basis.data() + 9);
  a.put("free.bullet.origin", b.origin), a.put("free.bullet.basis", basis);
  a.put("free.bullet.linear_velocity", b.linear_velocity), a.put("free.bullet.angular_velocity", b.angular_velocity);
  a.put("free.bullet.angle", b.angle), a.put("free.bullet.wrapped", b.wrapped);
  a.put_ints("free.bullet.contacts", b.contacts);
  put_rigid(a, "free.before", before_), put_rigid(a, "free.after", after_);
  a.put_int("free.in_block", in_block_), a.put_int("free.loads", loads_), a.put_int("free.substeps", substeps_);
  a.put("free.load_force", load_force_), a.put("free.load_torque", load_torque_), a.put("free.impulse", impulse_);
  a.put("free.dissipated_rigid", dissipated_rigid_), a.put("free.work_on_container", work_on_container_);
  a.put("free.fraction", fraction_);
}

void FreeRolling::restore_state(const restart::StateArchive& a) {
  if (a.integer("free.substeps") != substeps_)
    throw restart::CheckpointError("the checkpoint was written with motion.substeps = " +
                                   std::to_string(a.integer("free.substeps")));
  rigid::RampWorld::BodyState b;
  b.origin = a.vec3("free.bullet.origin");
  const auto& basis = a.real_array("free.bullet.basis");
  if (basis.size() != 9) throw restart::CheckpointError("checkpoint entry 'free.bullet.basis' is not 3 x 3");
  std::copy(basis.begin(), basis.end(), b.basis.data());
  b.linear_velocity = a.vec3("free.bullet.linear_velocity"), b.angular_velocity = a.vec3("free.bullet.angular_velocity");
  b.angle = a.real("free.bullet.angle"), b.wrapped = a.real("free.bullet.wrapped");
  b.contacts = a.int_array("free.bullet.contacts");
  before_ = get_rigid(a, "free.before"), after_ = get_rigid(a, "free.after");
  // A fresh Bullet world, so nothing of the one built for t = 0 lingers; the start pose given
  // here is replaced at once by the saved body and contacts.
  const rigid::ContainerBody body = rigid_->body();
  rigid_ = std::make_unique<rigid::RampWorld>(ramp_, body, gravity_, substeps_ * dt_, before_.axis, before_.angle);
  try {
    rigid_->set_body_state(b);
  } catch (const std::exception& e) {
    throw restart::CheckpointError(std::string("cannot restore the container's Bullet state: ") + e.what());
  }
  in_block_ = static_cast<int>(a.integer("free.in_block")), loads_ = static_cast<int>(a.integer("free.loads"));
  load_force_ = a.vec3("free.load_force"), load_torque_ = a.vec3("free.load_torque"), impulse_ = a.vec3("free.impulse");
  dissipated_rigid_ = a.real("free.dissipated_rigid"), work_on_container_ = a.real("free.work_on_container");
  fraction_ = a.real("free.fraction");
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
