#include "dem/superquadric_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace drumroll::dem {

SuperquadricMass superquadric_mass(const Vec3& h, double n, double density) {
  const double g1 = std::tgamma(1.0 / n);
  const double v_unit = 8.0 / (n * n * n) * g1 * g1 * g1 / std::tgamma(3.0 / n + 1.0);
  const double m2_unit = 8.0 / (n * n * n) * g1 * g1 * std::tgamma(3.0 / n) /
                         std::tgamma(5.0 / n + 1.0);
  const double abc = h.x() * h.y() * h.z();
  SuperquadricMass out;
  out.volume = v_unit * abc;
  out.mass = density * out.volume;
  const double s = density * abc * m2_unit;
  const Vec3 sq = h.cwiseProduct(h);
  out.inertia = Vec3(s * (sq.y() + sq.z()), s * (sq.x() + sq.z()), s * (sq.x() + sq.y()));
  return out;
}

double superquadric_bound_radius(const Vec3& h, double n) {
  // Farthest surface point: maximise |x|^2 on the surface. For n > 2 the Lagrange condition gives
  // x_i proportional to a_i^(n/(n-2)), so |x|_max = (sum a_i^(2n/(n-2)))^((n-2)/(2n)). Axes are
  // scaled by the largest one first so the large exponents near n = 2 cannot overflow.
  const double amax = h.maxCoeff();
  if (n <= 2.0 + 1e-12) return amax;
  const double p = 2.0 * n / (n - 2.0);
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += std::pow(h[i] / amax, p);
  return std::max(amax, amax * std::pow(sum, 1.0 / p));
}

}  // namespace drumroll::dem
