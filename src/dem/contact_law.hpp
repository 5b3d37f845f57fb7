#pragma once
// The contact law, written once for every contact (sphere pairs in SIMD lanes, super-quadric
// pairs, walls): the normal spring-dashpot of paper eq. (1) and the tangential spring-dashpot
// with its Coulomb cap of eq. (2), on one contact's components. Branches are selects, so the
// pair lanes (pair_lanes.hpp) vectorise the same function that contact_force() calls.
//
// Normal: F_n = k_n dx - C_n v_n while the surfaces overlap, C_n = 2 zeta sqrt(m* k_n) with zeta
// from the restitution (contact_params.hpp) and m* the pair's effective mass. Unclipped (the
// default), the dashpot may pull briefly at the end of a contact, which is what makes the
// rebound exactly e; clipped, F_n >= 0 and zeta is re-derived so the rebound still equals e.
//
// Tangential: F_t = min(mu F_n, k_t int v_t dt + C_t v_t). The spring displacement is integrated
// over the life of the contact and kept between steps; each step it is first rotated into the
// current tangent plane (length kept, so the rotation stores or releases no energy). When the
// trial force (spring + dashpot) exceeds the Coulomb limit the contact slides: spring and dashpot
// are both scaled by s = mu F_n / |trial| < 1, so the total is capped at the limit and the spring
// is truncated, never stretched. Losses over the step: the dashpots', and while sliding the work
// the friction force extracts from the relative motion less the dashpot's share and the change of
// the stored spring energy (counting instead the energy truncated from the trial spring would
// also count the trial increment k_t |v_t dt|^2 / 2, which the capped force never did work for:
// a first-order error in the ledger).
#include <cmath>
#include <limits>

#include "dem/contact_params.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

// A law's coefficients as the contact loops read them, derived from its inputs once (the
// clipped law's damping ratio takes a bisection): built per world, not per contact.
struct LawTerms {
  double k_n, k_t, mu, zeta, tangential_ratio;
  double floor;  // the lowest normal force: 0 clipped; unclipped -inf, never reached
  explicit LawTerms(const ContactLaw& law)
      : k_n(law.k_n), k_t(law.k_t), mu(law.friction), zeta(damping_ratio(law)),
        tangential_ratio(law.tangential_damping_ratio),
        floor(law.clip_attractive ? 0.0 : -std::numeric_limits<double>::infinity()) {}
};

// C_n of a pair of effective mass m*, constant over the contact (the contact caches it).
inline double normal_damping(const LawTerms& c, double m_eff) { return 2.0 * c.zeta * std::sqrt(m_eff * c.k_n); }

// What one contact does over a step: the force on i (the partner receives its opposite) and the
// step's losses.
struct LawResult {
  double fx, fy, fz;
  double e_normal, e_tangential, e_sliding;  // [J]
};

// n: unit normal from the partner into i; overlap > 0 [m]; h, e: relative velocity of i's
// material point over the partner's at t(n+1/2) (integrates the spring) and predicted at t(n+1)
// (drives the dashpots; contact_force.hpp says why) [m/s]; c_n: C_n [N s/m]; s: the tangential
// spring displacement, updated in place [m].
inline LawResult contact_law(const LawTerms& c, double nx, double ny, double nz, double overlap, double hx,
                             double hy, double hz, double ex, double ey, double ez, double c_n, double dt,
                             double& sx, double& sy, double& sz) {
  // Normal: the dashpot on the predicted normal velocity, floored for the clipped law.
  const double vn_end = ex * nx + ey * ny + ez * nz;
  const double vn_half = hx * nx + hy * ny + hz * nz;
  const double vth_x = hx - vn_half * nx, vth_y = hy - vn_half * ny, vth_z = hz - vn_half * nz;
  const double vte_x = ex - vn_end * nx, vte_y = ey - vn_end * ny, vte_z = ez - vn_end * nz;
  const double elastic = c.k_n * overlap;
  double dashpot = -c_n * vn_end;
  if (elastic + dashpot < c.floor) dashpot = -elastic;
  const double fn = elastic + dashpot;

  // The spring rotated into the tangent plane: it loses its normal part and keeps its length.
  // The normal turns little in one step, so the share r lost is tiny and the rescale
  // 1/sqrt(1 - r) ~ 1 + r/2 + 3r^2/8 is exact to round-off; otherwise take the square root.
  const double before = sx * sx + sy * sy + sz * sz;
  const double along = sx * nx + sy * ny + sz * nz;
  sx -= along * nx, sy -= along * ny, sz -= along * nz;
  const double r = before > 0.0 ? along * along / before : 0.0;
  const double rescale = r < 1e-5 ? 1.0 + r * (0.5 + 0.375 * r) : (r < 1.0 ? 1.0 / std::sqrt(r < 1.0 ? 1.0 - r : 1.0) : 1.0);
  sx *= rescale, sy *= rescale, sz *= rescale;

  // Tangential: spring plus dashpot, capped at mu F_n (both scaled when sliding).
  const double stored_before = 0.5 * c.k_t * (sx * sx + sy * sy + sz * sz);
  sx += vth_x * dt, sy += vth_y * dt, sz += vth_z * dt;
  const double c_t = c.tangential_ratio * c_n;
  const double tx = -c.k_t * sx - c_t * vte_x, ty = -c.k_t * sy - c_t * vte_y, tz = -c.k_t * sz - c_t * vte_z;
  const double limit = c.mu * (fn > 0.0 ? fn : 0.0);
  const double trial2 = tx * tx + ty * ty + tz * tz;
  const bool sliding = trial2 > limit * limit;
  const double scale = sliding ? limit / std::sqrt(sliding ? trial2 : 1.0) : 1.0;
  const double ftx = tx * scale, fty = ty * scale, ftz = tz * scale;
  sx *= scale, sy *= scale, sz *= scale;
  const double vte2 = vte_x * vte_x + vte_y * vte_y + vte_z * vte_z;

  LawResult out;
  out.e_normal = -dashpot * vn_end * dt;
  out.e_tangential = (sliding ? scale * c_t : c_t) * vte2 * dt;
  out.e_sliding = sliding ? -(ftx * vte_x + fty * vte_y + ftz * vte_z) * dt - out.e_tangential -
                                (0.5 * c.k_t * (sx * sx + sy * sy + sz * sz) - stored_before)
                          : 0.0;
  out.fx = fn * nx + ftx, out.fy = fn * ny + fty, out.fz = fn * nz + ftz;
  return out;
}

inline double normal_elastic_energy(const LawTerms& c, double overlap) {
  return overlap > 0.0 ? 0.5 * c.k_n * overlap * overlap : 0.0;
}

inline double tangential_elastic_energy(const LawTerms& c, const Vec3& xi) { return 0.5 * c.k_t * xi.squaredNorm(); }

}  // namespace drumroll::dem
