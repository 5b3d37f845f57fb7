#include "dem/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drumroll::dem {

StepLimits step_limits(const Particles& p, const ContactLaw& pp, const ContactLaw& pw) {
  StepLimits out;
  if (p.empty()) {
    out.critical = std::numeric_limits<double>::infinity();
    out.contact_duration = out.critical;
    return out;
  }
  double w2max = 0, mmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.props.mass[i];
    const double r = p.props.bound_radius[i];
    const double rot = 1.0 + m * r * r / p.props.inertia[i].minCoeff();
    const double rot_n = p.props.shape[i] == ShapeKind::Sphere ? 1.0 : rot;
    const double pair = std::max(pp.k_n * rot_n, pp.k_t * rot) * 2.0 / m;
    const double wall = std::max(pw.k_n * rot_n, pw.k_t * rot) / m;
    w2max = std::max({w2max, pair, wall});
    mmin = std::min(mmin, m);
  }
  // The laws' own damping ratios (a clipped law needs a larger one for the same restitution).
  const double zpp = damping_ratio(pp), zeta = std::max(zpp, damping_ratio(pw));
  out.critical = 2.0 / std::sqrt(w2max) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  const double w0 = std::sqrt(pp.k_n / (0.5 * mmin));
  out.contact_duration = kPi / (w0 * std::sqrt(1.0 - zpp * zpp));
  return out;
}

}  // namespace drumroll::dem
