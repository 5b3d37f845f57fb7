#include "dem/fill_drift.hpp"

#include <algorithm>
#include <cmath>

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
  // Near-singular (grains on one line) or degenerate: no common turn; the bound stays valid.
  if (!(scale > 0) || !(inertia.determinant() > 1e-9 * scale * scale * scale)) return r;
  const Vec3 omega = inertia.ldlt().solve(L);
  if (omega.allFinite()) r.omega = omega;
  if (!r.centre.allFinite() || !r.velocity.allFinite()) r = RigidVelocity{};
  return r;
}

void FillDrift::restart(std::size_t grains) {
  drift_.assign(grains, 0.0);
  counting_ = false;
}

void FillDrift::finish_step(const MassMoments& moments, double dt) {
  rigid_ = moments.rigid_fit();
  rigid_.centre += dt * rigid_.velocity;
  counting_ = true;
}

}  // namespace drumroll::dem
