#include "dem/fill_drift.hpp"

#include <cmath>
#include <utility>

namespace drumroll::dem {

RigidVelocity MassMoments::rigid_fit() const {
  RigidVelocity r;
  if (!(mass > 0)) return r;
  r.centre = mx / mass;
  r.velocity = mv / mass;
  // About the centre of mass: L = sum m (x - X) x (v - V), I = tr(S) 1 - S with S the centred
  // second moment sum m (x - X)(x - X)^T.
  const Vec3 L = mx_cross_v - mass * r.centre.cross(r.velocity);
  const Mat3 S = mxx - mass * r.centre * r.centre.transpose();
  const Mat3 inertia = S.trace() * Mat3::Identity() - S;
  const double scale = inertia.trace();
  if (!r.centre.allFinite() || !r.velocity.allFinite()) return RigidVelocity{};
  // Near-singular (grains on one line) or degenerate: no common turn; the bound stays valid.
  if (!(scale > 0) || !(inertia.determinant() > 1e-9 * scale * scale * scale)) return r;
  const Vec3 omega = inertia.ldlt().solve(L);
  if (omega.allFinite()) r.omega = omega;
  return r;
}

void FillDrift::restart(std::size_t grains) {
  drift_.assign(grains, 0.0);
  counting_ = false;
}

void FillDrift::set_rigid(const RigidVelocity& rigid, double dt) {
  rigid_ = rigid;
  omega2_ = rigid_.omega.squaredNorm();
  turn2_half_ = 0.5 * omega2_ * dt * dt;
}

void FillDrift::finish_step(const MassMoments* moments, double dt) {
  RigidVelocity next = moments ? moments->rigid_fit() : rigid_;
  next.centre += dt * next.velocity;
  set_rigid(next, dt);
  counting_ = true;
}

void FillDrift::restore(std::vector<double> drift, const RigidVelocity& rigid, bool counting, double dt) {
  drift_ = std::move(drift);
  set_rigid(rigid, dt);
  counting_ = counting;
}

}  // namespace drumroll::dem
