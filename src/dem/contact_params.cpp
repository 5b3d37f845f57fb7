#include "dem/contact_params.hpp"

#include <cmath>

#include "dem/math.hpp"

namespace drumroll::dem {

double damping_ratio_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}

double clipped_restitution(double zeta) {
  // Dimensionless oscillator x'' + 2 zeta x' + x = 0, x(0) = 0, x'(0) = 1 (unit natural
  // frequency). The contact ends at the first t > 0 where x + 2 zeta x' = 0 (force zero), or
  // where x returns to 0 if that comes first; the rebound speed is -x' at that instant.
  // Classical RK4 with a fine step: this runs once per contact law at setup.
  const double h = 1e-4;
  double x = 0, v = 1;
  auto acc = [zeta](double xx, double vv) { return -xx - 2.0 * zeta * vv; };
  for (int it = 0; it < 2000000; ++it) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double force = xn + 2.0 * zeta * vn;
    if (force <= 0.0 || xn <= 0.0) {
      // Linear interpolation to the crossing keeps the result smooth in zeta.
      const double f0 = (force <= 0.0) ? x + 2.0 * zeta * v : x;
      const double f1 = (force <= 0.0) ? force : xn;
      const double s = f0 / (f0 - f1);
      return -(v + s * (vn - v));
    }
    x = xn, v = vn;
  }
  return 0.0;
}

double damping_ratio_for_clipped_restitution(double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = 20.0;  // clipped_restitution decreases monotonically in zeta
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (clipped_restitution(mid) > e) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double damping_ratio(const ContactLaw& law) {
  return law.clip_attractive ? damping_ratio_for_clipped_restitution(law.restitution)
                             : damping_ratio_for_restitution(law.restitution);
}

}  // namespace drumroll::dem
