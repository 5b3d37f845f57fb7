#pragma once
// The contact of two spheres, sphere_sphere() followed by contact_force(), for kPairLanes
// pairs at once. A touching pair is a long dependency chain (a square root, a division, the
// tangent-plane rotation, the Coulomb cap) with branches that the drum's sliding contacts make
// unpredictable; here the branches become selects and the pairs advance side by side in SIMD
// lanes. tests/dem/test_sphere_pair_lanes.cpp holds it to the scalar functions it mirrors.
//
// Each lane is one pair with grain i's and grain j's state copied in; the caller gathers the
// pairs, calls solve_sphere_pairs() and adds the results to the grains in its own order.
#include <cmath>
#include <cstdint>
#include <limits>

#include "dem/contact_params.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

inline constexpr int kPairLanes = 8;

// What the pair pass reads of a grain's motion, copied from the particle arrays once a step:
// two cache lines instead of one in each of six arrays. The force pass gathers it for both grains
// of every touching pair, the screening's slack and carry read v and omega of the first line.
// Paper scene, 800 steps on 2 threads, six interleaved rounds each (bench/README.md): the loop
// took 6 % less time in the packed bed after release (t = 0.1 s) and 5 % less at the end
// (t = 0.9 s), 3 % more at t = 0.3 s, where few pairs touch and the copy barely pays back.
struct alignas(64) GrainMotion {
  Vec3 v, omega, x, v_end, omega_end;  // at t(n+1/2), x at t(n+1), the predictions at t(n+1)
  double inv_mass;
};
static_assert(sizeof(GrainMotion) == 128);

struct PairLanes {
  static constexpr int W = kPairLanes;
  // In: both grains (position, bounding radius, velocity and spin at t(n+1/2), the same
  // predicted at t(n+1), inverse mass) and the pair's history (spring, C_n or 0 if not yet set).
  double xi[3][W], xj[3][W], ri[W], rj[W];
  double vi[3][W], wi[3][W], vj[3][W], wj[3][W];
  double vi_end[3][W], wi_end[3][W], vj_end[3][W], wj_end[3][W];
  double inv_mi[W], inv_mj[W];
  double spring[3][W], damping[W];
  // In for solve_pairs_at_contacts only: whether the pair touches, and if so its normal (from j
  // into i), contact point and overlap (overlap is an output of solve_sphere_pairs).
  double normal[3][W], point[3][W];
  // Out: whether the spheres overlap (solve_sphere_pairs); if so the force on i, the torques it exerts about each
  // centre (arm x force: i receives +torque_i, j receives -torque_j), the step's losses, and
  // the history to keep (spring is updated in place, damping set).
  std::int64_t touching[W];  // 1 if the spheres overlap, else 0 (a bool lane would stop the vectoriser)
  double force[3][W], torque_i[3][W], torque_j[3][W];
  double e_normal[W], e_tangential[W], e_sliding[W];
  double overlap[W];
};

// All lanes of p (a fixed count vectorises; lanes the caller did not fill hold stale inputs and
// their outputs are ignored). dt: the step over which the spring is integrated and the losses
// are counted (contact_force's dt). kSpheres: the geometry from the centres and radii, else
// given.
template <bool kSpheres>
inline void solve_pairs(const ContactLaw& law, double dt, PairLanes& p) {
  const double k_n = law.k_n, k_t = law.k_t, mu = law.friction;
  const double zeta = law.damping_ratio, tangential_ratio = law.tangential_damping_ratio;
  // The clipped law floors the normal force at zero; the unclipped one never reaches this floor.
  const double floor = law.clip_attractive ? 0.0 : -std::numeric_limits<double>::infinity();
#pragma omp simd
  for (int l = 0; l < PairLanes::W; ++l) {
    // A lane that does not touch still runs the arithmetic (on a safe geometry); its results
    // are not used.
    bool touching;
    double nx, ny, nz, overlap, px, py, pz;
    if constexpr (kSpheres) {
      // sphere_sphere: the normal points from j to i, the contact point mid-overlap.
      const double dx = p.xi[0][l] - p.xj[0][l], dy = p.xi[1][l] - p.xj[1][l], dz = p.xi[2][l] - p.xj[2][l];
      const double sum = p.ri[l] + p.rj[l];
      const double dist2 = dx * dx + dy * dy + dz * dz;
      touching = dist2 < sum * sum && dist2 != 0.0;
      const double dist = std::sqrt(touching ? dist2 : 1.0);
      nx = dx / dist, ny = dy / dist, nz = dz / dist;
      overlap = sum - dist;
      const double reach = p.ri[l] - 0.5 * overlap;
      px = p.xi[0][l] - reach * nx, py = p.xi[1][l] - reach * ny, pz = p.xi[2][l] - reach * nz;
    } else {
      touching = p.touching[l] != 0;
      nx = p.normal[0][l], ny = p.normal[1][l], nz = p.normal[2][l];
      overlap = p.overlap[l];
      px = p.point[0][l], py = p.point[1][l], pz = p.point[2][l];
    }
    const double aix = px - p.xi[0][l], aiy = py - p.xi[1][l], aiz = pz - p.xi[2][l];
    const double ajx = px - p.xj[0][l], ajy = py - p.xj[1][l], ajz = pz - p.xj[2][l];

    // Relative velocity of i's material point over j's, at t(n+1/2) and predicted at t(n+1).
    const double hx = p.vi[0][l] + (p.wi[1][l] * aiz - p.wi[2][l] * aiy) - p.vj[0][l] - (p.wj[1][l] * ajz - p.wj[2][l] * ajy);
    const double hy = p.vi[1][l] + (p.wi[2][l] * aix - p.wi[0][l] * aiz) - p.vj[1][l] - (p.wj[2][l] * ajx - p.wj[0][l] * ajz);
    const double hz = p.vi[2][l] + (p.wi[0][l] * aiy - p.wi[1][l] * aix) - p.vj[2][l] - (p.wj[0][l] * ajy - p.wj[1][l] * ajx);
    const double ex = p.vi_end[0][l] + (p.wi_end[1][l] * aiz - p.wi_end[2][l] * aiy) - p.vj_end[0][l] - (p.wj_end[1][l] * ajz - p.wj_end[2][l] * ajy);
    const double ey = p.vi_end[1][l] + (p.wi_end[2][l] * aix - p.wi_end[0][l] * aiz) - p.vj_end[1][l] - (p.wj_end[2][l] * ajx - p.wj_end[0][l] * ajz);
    const double ez = p.vi_end[2][l] + (p.wi_end[0][l] * aiy - p.wi_end[1][l] * aix) - p.vj_end[2][l] - (p.wj_end[0][l] * ajy - p.wj_end[1][l] * ajx);

    // normal_damping, once per contact.
    const double c_n = p.damping[l] == 0.0
                           ? 2.0 * zeta * std::sqrt(1.0 / (p.inv_mi[l] + p.inv_mj[l]) * k_n)
                           : p.damping[l];

    // normal_force: the dashpot on the predicted normal velocity.
    const double vn_end = ex * nx + ey * ny + ez * nz;
    const double vn_half = hx * nx + hy * ny + hz * nz;
    const double vth_x = hx - vn_half * nx, vth_y = hy - vn_half * ny, vth_z = hz - vn_half * nz;
    const double vte_x = ex - vn_end * nx, vte_y = ey - vn_end * ny, vte_z = ez - vn_end * nz;
    const double elastic = k_n * overlap;
    double dashpot = -c_n * vn_end;
    if (elastic + dashpot < floor) dashpot = -elastic;
    const double fn = elastic + dashpot;
    const double e_normal = -dashpot * vn_end * dt;

    // rotate_into_tangent_plane: the spring loses its normal part and keeps its length.
    double sx = p.spring[0][l], sy = p.spring[1][l], sz = p.spring[2][l];
    const double before = sx * sx + sy * sy + sz * sz;
    const double along = sx * nx + sy * ny + sz * nz;
    sx -= along * nx, sy -= along * ny, sz -= along * nz;
    const double e = before > 0.0 ? along * along / before : 0.0;
    const double rescale = e < 1e-5 ? 1.0 + e * (0.5 + 0.375 * e) : (e < 1.0 ? 1.0 / std::sqrt(e < 1.0 ? 1.0 - e : 1.0) : 1.0);
    sx *= rescale, sy *= rescale, sz *= rescale;

    // tangential_force: spring plus dashpot, capped at mu F_n (both scaled when sliding).
    const double stored_before = 0.5 * k_t * (sx * sx + sy * sy + sz * sz);
    sx += vth_x * dt, sy += vth_y * dt, sz += vth_z * dt;
    const double c_t = tangential_ratio * c_n;
    const double tx = -k_t * sx - c_t * vte_x, ty = -k_t * sy - c_t * vte_y, tz = -k_t * sz - c_t * vte_z;
    const double limit = mu * (fn > 0.0 ? fn : 0.0);
    const double trial2 = tx * tx + ty * ty + tz * tz;
    const bool sliding = trial2 > limit * limit;
    const double scale = sliding ? limit / std::sqrt(sliding ? trial2 : 1.0) : 1.0;
    const double ftx = tx * scale, fty = ty * scale, ftz = tz * scale;
    sx *= scale, sy *= scale, sz *= scale;
    const double vte2 = vte_x * vte_x + vte_y * vte_y + vte_z * vte_z;
    const double e_tangential = (sliding ? scale * c_t : c_t) * vte2 * dt;
    const double e_sliding =
        sliding ? -(ftx * vte_x + fty * vte_y + ftz * vte_z) * dt - e_tangential -
                      (0.5 * k_t * (sx * sx + sy * sy + sz * sz) - stored_before)
                : 0.0;

    const double fx = fn * nx + ftx, fy = fn * ny + fty, fz = fn * nz + ftz;
    p.touching[l] = touching;
    p.force[0][l] = fx, p.force[1][l] = fy, p.force[2][l] = fz;
    p.torque_i[0][l] = aiy * fz - aiz * fy, p.torque_i[1][l] = aiz * fx - aix * fz, p.torque_i[2][l] = aix * fy - aiy * fx;
    p.torque_j[0][l] = ajy * fz - ajz * fy, p.torque_j[1][l] = ajz * fx - ajx * fz, p.torque_j[2][l] = ajx * fy - ajy * fx;
    p.e_normal[l] = e_normal, p.e_tangential[l] = e_tangential, p.e_sliding[l] = e_sliding;
    p.overlap[l] = overlap;
    p.damping[l] = c_n;
    p.spring[0][l] = sx, p.spring[1][l] = sy, p.spring[2][l] = sz;
  }
}

inline void solve_sphere_pairs(const ContactLaw& law, double dt, PairLanes& p) { solve_pairs<true>(law, dt, p); }
inline void solve_pairs_at_contacts(const ContactLaw& law, double dt, PairLanes& p) { solve_pairs<false>(law, dt, p); }

}  // namespace drumroll::dem
