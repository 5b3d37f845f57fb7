#pragma once
// Stability limit of the explicit step for the linear spring-dashpot. For an oscillator of natural
// frequency w and damping ratio zeta, central differences / velocity Verlet are stable for
//   dt < (2 / w) (sqrt(1 + zeta^2) - zeta)        (Belytschko & Hughes, 1983)
// The stiffest oscillator is taken over normal and tangential springs, over particle-particle
// (m* = m/2, the partner as light as the grain itself) and particle-wall (m* = m) contacts. A
// force with a lever arm r about the centre also turns the grain, which raises the oscillator's
// inverse mass to (1 + m r^2 / I_min) / m*: for tangential forces on any grain, and for normal
// forces on non-spherical ones, whose normal need not pass through the centre (r up to the
// bounding radius: for the paper's grains this makes the step about half a sphere's).
#include "dem/contact_params.hpp"
#include "dem/particles.hpp"

namespace drumroll::dem {

struct StepLimits {
  double critical = 0.0;          // largest stable step [s]
  double contact_duration = 0.0;  // pi / w_d of the lightest particle-particle pair [s]
};

StepLimits step_limits(const Particles& p, const ContactLaw& particle_law, const ContactLaw& wall_law);

}  // namespace drumroll::dem
