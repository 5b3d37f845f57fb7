#pragma once
// Super-quadric |x/a|^n + |y/b|^n + |z/c|^n <= 1 (body frame, one blockiness n >= 2):
// closed-form mass properties and bounding volumes.
//
// Mass properties follow from the Dirichlet integral over the unit super-ball B_n:
//   int_B |x|^p |y|^q |z|^r dV = (8/n^3) G((p+1)/n) G((q+1)/n) G((r+1)/n) / G((p+q+r+3)/n + 1)
// with G the Gamma function (Jaklic, Leonardis & Solina, "Segmentation and Recovery of
// Superquadrics", 2000, ch. 2). Hence V = 8abc G(1+1/n)^3 / G(1+3/n) and
// I_xx = rho abc (b^2 + c^2) M2 with M2 = (8/n^3) G(1/n)^2 G(3/n) / G(5/n + 1).
#include "dem/math.hpp"

namespace drumroll::dem {

struct SuperquadricMass {
  double volume = 0;  // [m^3]
  double mass = 0;    // [kg]
  Vec3 inertia;       // principal moments about the centre, body axes [kg m^2]
};

SuperquadricMass superquadric_mass(const Vec3& half_axes, double blockiness, double density);

// Radius of the smallest sphere about the centre containing the grain.
double superquadric_bound_radius(const Vec3& half_axes, double blockiness);

}  // namespace drumroll::dem
