#pragma once
// Closed form of one linear spring-dashpot contact (paper eq. 1) as a damped oscillator of the
// pair's effective mass: what the head-on tests and validation/checks compare the solver with.
#include <cmath>

#include "dem/contact_params.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

struct LinearContactOscillator {
  double w0, zeta, wd;  // natural and damped frequency [rad/s], damping ratio
  LinearContactOscillator(const ContactLaw& law, double m_eff)
      : w0(std::sqrt(law.k_n / m_eff)), zeta(damping_ratio(law)), wd(w0 * std::sqrt(1 - zeta * zeta)) {}
  double duration() const { return kPi / wd; }
  // Peak overlap of an impact at normal speed v0, at the time the overlap rate vanishes.
  double max_overlap(double v0) const {
    const double tm = std::atan2(std::sqrt(1 - zeta * zeta), zeta) / wd;
    return v0 / wd * std::exp(-zeta * w0 * tm) * std::sin(wd * tm);
  }
};

}  // namespace drumroll::dem
