#pragma once
// The contact pipeline shared by every shape pair and wall: geometry -> relative velocity ->
// normal force -> tangential force. Pure function of its arguments plus the pair's spring history.
#include "dem/contact_geometry.hpp"
#include "dem/contact_normal.hpp"
#include "dem/contact_tangential.hpp"

namespace drumroll::dem {

struct ContactResult {
  Vec3 force = Vec3::Zero();  // on particle i (the partner receives -force) [N]
  double e_normal = 0.0;      // normal dashpot loss this step [J]
  double e_tangential = 0.0;  // tangential dashpot loss this step [J]
  double e_sliding = 0.0;     // Coulomb sliding loss this step [J]
};

// Relative velocities at the contact (i's material point minus the partner's) [m/s]:
//  v_half, at t(n+1/2), integrates the tangential spring like the positions are integrated;
//  v_end, the velocity predicted at t(n+1) = v(n+1/2) + dt/2 a(n), drives the dashpots. Using
//  the half-step velocity there would lag the damping by half a step: a first-order error in the
//  restitution and in the energy ledger; the prediction makes both second order.
// damping: the pair's C_n (normal_damping); xi: the pair's tangential spring (in/out).
inline ContactResult contact_force(const ContactLaw& law, const ContactGeometry& g,
                                   const Vec3& v_half, const Vec3& v_end, double damping, double dt,
                                   Vec3& xi) {
  const double vn_end = v_end.dot(g.normal);
  const Vec3 vt_half = v_half - v_half.dot(g.normal) * g.normal;
  const Vec3 vt_end = v_end - vn_end * g.normal;
  const NormalForce fn = normal_force(law, g.overlap, vn_end, damping, dt);
  rotate_into_tangent_plane(xi, g.normal);
  const TangentialForce ft = tangential_force(law, xi, vt_half, vt_end, fn.force, fn.damping, dt);
  ContactResult r;
  r.force = fn.force * g.normal + ft.force;
  r.e_normal = fn.dashpot_energy;
  r.e_tangential = ft.dashpot_energy;
  r.e_sliding = ft.sliding_energy;
  return r;
}

inline double normal_elastic_energy(const ContactLaw& law, double overlap) {
  return overlap > 0.0 ? 0.5 * law.k_n * overlap * overlap : 0.0;
}

}  // namespace drumroll::dem
