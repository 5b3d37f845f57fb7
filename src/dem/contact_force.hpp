#pragma once
// One contact of a given geometry (walls, tests): its relative velocities into the contact law
// (contact_law.hpp), the function the pair lanes call too. Pure function of its arguments plus
// the pair's spring history.
#include "dem/contact_geometry.hpp"
#include "dem/contact_law.hpp"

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
inline ContactResult contact_force(const LawTerms& law, const ContactGeometry& g,
                                   const Vec3& v_half, const Vec3& v_end, double damping, double dt,
                                   Vec3& xi) {
  const Vec3& n = g.normal;
  const LawResult r = contact_law(law, n[0], n[1], n[2], g.overlap, v_half[0], v_half[1], v_half[2], v_end[0], v_end[1],
                                  v_end[2], damping, dt, xi[0], xi[1], xi[2]);
  ContactResult out;
  out.force = Vec3(r.fx, r.fy, r.fz);
  out.e_normal = r.e_normal, out.e_tangential = r.e_tangential, out.e_sliding = r.e_sliding;
  return out;
}

}  // namespace drumroll::dem
