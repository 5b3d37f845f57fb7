#pragma once
// Contact-law inputs for one pair category (particle-particle or particle-wall), as the scenario
// gives them. What the force loops read is derived from these once (LawTerms, contact_law.hpp).

namespace drumroll::dem {

struct ContactLaw {
  double k_n = 600.0;                     // normal spring stiffness [N/m]
  double k_t = 600.0 * 2.0 / 7.0;         // tangential spring stiffness [N/m]
  double restitution = 0.75;              // target normal restitution e in (0, 1]
  double friction = 0.7;                  // Coulomb coefficient mu [-]
  double tangential_damping_ratio = 1.0;  // C_t = ratio * C_n [-]
  bool clip_attractive = false;           // clip the total normal force at zero
};

// Damping ratio of the unclipped linear spring-dashpot giving restitution e:
//   zeta = -ln e / sqrt(pi^2 + ln^2 e)   (e.g. Schwager & Poeschel, Phys. Rev. E 75, 2007).
double damping_ratio_for_restitution(double e);

// Restitution of the linear spring-dashpot whose total normal force is clipped at zero, for a
// damping ratio zeta: the contact ends when the force (not the overlap) returns to zero.
double clipped_restitution(double zeta);

// Damping ratio that makes the clipped model rebound with restitution e (inverted by bisection).
double damping_ratio_for_clipped_restitution(double e);

// The damping ratio zeta of a law, C_n = 2 zeta sqrt(m* k_n): the one that gives its restitution
// with its clipping choice.
double damping_ratio(const ContactLaw& law);

}  // namespace drumroll::dem
