#pragma once
// Velocity Verlet (kick-drift-kick), second order. Forces of step n+1 are evaluated with the
// half-step velocities v_{n+1/2}, the usual choice for velocity-dependent (dashpot) forces.
//
// Rotation: spheres (isotropic inertia) advance omega directly. Grains with a full inertia tensor
// use the symplectic splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107, 1997):
// half kick of the body-frame angular momentum, then the free rotation over dt split into exact
// rotations about the body axes x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2), then the second half kick.
// It conserves angular momentum exactly and energy without drift in torque-free motion. These
// grains are updated four at a time (rotation_lanes.hpp). The angular velocity at the end of the
// step, for the dashpots, is extrapolated with the current torque; for a full inertia tensor that
// neglects the gyroscopic term, an O(dt) correction to a dt/2 extrapolation.
#include "dem/particles.hpp"

namespace drumroll::dem {

// v += dt/2 f/m, x += dt v; angular half kick and the free rotation over dt (for spheres only
// if sphere_orientation: theirs is output only). Returns the largest grain speed over the
// drift, for the neighbour-list staleness bound. Then, the step's forces read for the last time,
// sets each grain's force to its weight m gravity and its torque to zero, where the step's
// contact pass starts adding: in the pass that reads them anyway, not in a pass of its own.
double kick_drift(Particles& p, double dt, bool sphere_orientation, const Vec3& gravity);
// v += dt/2 f/m; angular half kick.
void kick(Particles& p, double dt);
// kick (the closing half kick of the step before), then kick_drift, in one pass over the grains
// instead of two: the same operations on every grain, so the same results to the bit.
double kick_then_kick_drift(Particles& p, double dt, bool sphere_orientation, const Vec3& gravity);

// Exact torque-free rotation of one body over dt, DLM splitting (exposed for tests).
void free_rotation(Quat& q, Vec3& angular_momentum_body, const Vec3& inertia, double dt);

}  // namespace drumroll::dem
