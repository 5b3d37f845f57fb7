#pragma once
// Normal contact force, paper eq. (1): F_n = k_n dx - C_n v_n, acting while the surfaces overlap.
// C_n = 2 zeta sqrt(m* k_n) with zeta from the restitution (contact_params.hpp) and m* the pair's
// effective mass. Unclipped (the default), the dashpot may pull briefly at the end of a contact,
// which is what makes the rebound exactly e. Clipped, F_n >= 0 and zeta is re-derived so the
// measured restitution still equals e.
#include <algorithm>
#include <cmath>

#include "dem/contact_params.hpp"

namespace drumroll::dem {

struct NormalForce {
  double force = 0.0;           // along the contact normal, > 0 repulsive [N]
  double damping = 0.0;         // C_n [N s/m], reused by the tangential dashpot
  double dashpot_energy = 0.0;  // energy the dashpot removed over the step [J]
};

// C_n of a pair of effective mass m*, constant over the contact (the contact caches it).
inline double normal_damping(const ContactLaw& law, double m_eff) {
  return 2.0 * law.damping_ratio * std::sqrt(m_eff * law.k_n);
}

// v_n: normal relative velocity (v_i - v_partner) . n, negative while approaching [m/s];
// damping: C_n [N s/m].
inline NormalForce normal_force(const ContactLaw& law, double overlap, double v_n, double damping,
                                double dt) {
  NormalForce out;
  out.damping = damping;
  const double spring = law.k_n * overlap;
  double dashpot = -out.damping * v_n;
  if (law.clip_attractive && spring + dashpot < 0.0) dashpot = -spring;
  out.force = spring + dashpot;
  out.dashpot_energy = -dashpot * v_n * dt;
  return out;
}

}  // namespace drumroll::dem
