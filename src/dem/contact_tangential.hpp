#pragma once
// Tangential contact force, paper eq. (2): F_t = min(mu F_n, k_t int v_t dt + C_t v_t).
// The spring displacement xi is integrated over the life of the contact and kept between steps;
// each step it is first rotated into the current tangent plane (magnitude preserved, so rotation
// stores or releases no energy). When the trial force (spring + dashpot) exceeds the Coulomb
// limit the contact slides: spring and dashpot are both scaled by s = mu F_n / |trial| < 1, so
// the total is capped at the limit and the spring is truncated, never stretched.
// Losses over the step: the dashpot's, s C_t |v_t|^2 dt; and while sliding, the work the
// friction force extracts from the relative motion less the dashpot's share and the change of
// the stored spring energy (non-negative by construction; counting instead the energy truncated
// from the trial spring would also count the trial increment k_t |v_t dt|^2 / 2, which the capped
// force never did work for: a first-order error in the ledger).
#include <algorithm>
#include <cmath>

#include "dem/contact_params.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

struct TangentialForce {
  Vec3 force = Vec3::Zero();    // on particle i [N]
  double dashpot_energy = 0.0;  // [J] over the step
  double sliding_energy = 0.0;  // [J] over the step
};

// Rotates a stored spring displacement into the plane normal to n, keeping its length.
inline void rotate_into_tangent_plane(Vec3& xi, const Vec3& n) {
  const double before = xi.squaredNorm();
  if (before == 0.0) return;
  const double along = xi.dot(n);
  xi -= along * n;
  // Rescale by 1/sqrt(1 - e), e = along^2 / before: the normal turns little in one step, so e is
  // tiny and the series 1 + e/2 + 3e^2/8 is exact to round-off; otherwise take the square root.
  const double e = along * along / before;
  if (e < 1e-5) xi *= 1.0 + e * (0.5 + 0.375 * e);
  else if (e < 1.0) xi *= 1.0 / std::sqrt(1.0 - e);
}

// vt_half: tangential relative velocity at t(n+1/2), integrated into the spring; vt_end: at
// t(n+1), for the dashpot (see contact_force.hpp); normal_force: F_n of eq. (1); c_n: C_n.
inline TangentialForce tangential_force(const ContactLaw& law, Vec3& xi, const Vec3& vt_half,
                                        const Vec3& vt_end, double normal_force, double c_n,
                                        double dt) {
  TangentialForce out;
  const double stored_before = 0.5 * law.k_t * xi.squaredNorm();
  xi += vt_half * dt;
  const double c_t = law.tangential_damping_ratio * c_n;
  const Vec3 trial = -law.k_t * xi - c_t * vt_end;
  const double limit = law.friction * std::max(normal_force, 0.0);
  const double trial2 = trial.squaredNorm();
  if (trial2 > limit * limit) {
    const double scale = limit / std::sqrt(trial2);
    out.force = trial * scale;
    xi *= scale;
    out.dashpot_energy = scale * c_t * vt_end.squaredNorm() * dt;
    out.sliding_energy = -out.force.dot(vt_end) * dt - out.dashpot_energy -
                         (0.5 * law.k_t * xi.squaredNorm() - stored_before);
  } else {
    out.force = trial;
    out.dashpot_energy = c_t * vt_end.squaredNorm() * dt;
  }
  return out;
}

inline double tangential_elastic_energy(const ContactLaw& law, const Vec3& xi) {
  return 0.5 * law.k_t * xi.squaredNorm();
}

}  // namespace drumroll::dem
