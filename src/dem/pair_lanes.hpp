#pragma once
// The contact of two spheres, sphere_sphere() followed by the contact law, for kPairLanes pairs
// at once. A touching pair is a long dependency chain (a square root, a division, the
// tangent-plane rotation, the Coulomb cap) with branches that the drum's sliding contacts make
// unpredictable; here the branches are selects (contact_law() is written so) and the pairs
// advance side by side in SIMD lanes. tests/dem/test_pair_lanes.cpp holds the lanes to
// sphere_sphere() + contact_force() pair by pair.
//
// Each lane is one pair with grain i's and grain j's state copied in; the caller gathers the
// pairs, calls solve_sphere_pairs() and adds the results to the grains in its own order.
#include <cmath>
#include <cstdint>
#include <limits>

#include "dem/contact_law.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

// Sixteen: each field fills two AVX-512 registers (four AVX2 ones), whose chains of square roots
// and divisions then overlap; faster than eight (bench/CHANGELOG.md).
inline constexpr int kPairLanes = 16;

// What the pair pass reads of a grain's motion, copied from the particle arrays once a step:
// two cache lines instead of one in each of six arrays. The force pass gathers it for both grains
// of every touching pair, the screening's slack and carry read v and omega of the first line.
// The copy pays in packed beds and barely breaks even where few pairs touch (bench/README.md).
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
inline void solve_pairs(const LawTerms& law, double dt, PairLanes& p) {
  // A copy: the lanes' stores could alias a referenced law, which would stop the vectoriser.
  const LawTerms c = law;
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

    // C_n once per contact, then the law.
    const double c_n = p.damping[l] == 0.0 ? normal_damping(c, 1.0 / (p.inv_mi[l] + p.inv_mj[l])) : p.damping[l];
    double sx = p.spring[0][l], sy = p.spring[1][l], sz = p.spring[2][l];
    const LawResult r = contact_law(c, nx, ny, nz, overlap, hx, hy, hz, ex, ey, ez, c_n, dt, sx, sy, sz);
    const double fx = r.fx, fy = r.fy, fz = r.fz;
    p.touching[l] = touching;
    p.force[0][l] = fx, p.force[1][l] = fy, p.force[2][l] = fz;
    p.torque_i[0][l] = aiy * fz - aiz * fy, p.torque_i[1][l] = aiz * fx - aix * fz, p.torque_i[2][l] = aix * fy - aiy * fx;
    p.torque_j[0][l] = ajy * fz - ajz * fy, p.torque_j[1][l] = ajz * fx - ajx * fz, p.torque_j[2][l] = ajx * fy - ajy * fx;
    p.e_normal[l] = r.e_normal, p.e_tangential[l] = r.e_tangential, p.e_sliding[l] = r.e_sliding;
    p.overlap[l] = overlap;
    p.damping[l] = c_n;
    p.spring[0][l] = sx, p.spring[1][l] = sy, p.spring[2][l] = sz;
  }
}

inline void solve_sphere_pairs(const LawTerms& law, double dt, PairLanes& p) { solve_pairs<true>(law, dt, p); }
inline void solve_pairs_at_contacts(const LawTerms& law, double dt, PairLanes& p) { solve_pairs<false>(law, dt, p); }

}  // namespace drumroll::dem
