#pragma once
// The energy ledger: where the grains' energy is at one instant, and where it went.
// Closure: E_kin + E_pot + E_elastic + E_dissipated - W_walls = E_0 (to the integrator's error).
#include <array>

#include "dem/particles.hpp"

namespace drumroll::dem {

struct EnergyTotals {
  double kinetic_translational = 0, kinetic_rotational = 0;
  double potential = 0;  // m g h relative to the reference height of the run
  double elastic_normal = 0, elastic_tangential = 0;
  std::array<double, kDissipationChannels> dissipated{};  // cumulative, by channel [J]
  double wall_work = 0;  // cumulative work done on the grains by moving walls [J]

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double elastic() const { return elastic_normal + elastic_tangential; }
  double dissipated_normal() const { return dissipated[kNormalDashpotPP] + dissipated[kNormalDashpotPW]; }
  double dissipated_tangential() const {
    return dissipated[kTangentialDashpotPP] + dissipated[kTangentialDashpotPW] +
           dissipated[kSlidingPP] + dissipated[kSlidingPW];
  }
  double dissipated_total() const { return dissipated_normal() + dissipated_tangential(); }
  double mechanical() const { return kinetic() + potential + elastic(); }
  // E - E_0 - W: zero for a perfect ledger.
  double residual(double initial) const { return mechanical() + dissipated_total() - initial - wall_work; }
};

// Sums over particles in fixed chunks, so the result does not depend on the thread count.
template <class F>
double deterministic_sum(std::size_t n, F&& term);

}  // namespace drumroll::dem

#include <omp.h>

#include <vector>

namespace drumroll::dem {
template <class F>
double deterministic_sum(std::size_t n, F&& term) {
  constexpr std::size_t kChunk = 2048;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> partial(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < chunks; ++c) {
    double s = 0;
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) s += term(i);
    partial[c] = s;
  }
  double total = 0;
  for (double p : partial) total += p;
  return total;
}
}  // namespace drumroll::dem
