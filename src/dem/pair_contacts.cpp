// Particle-particle contacts: one pass over the neighbour-list entries writes each pair's force,
// contact point and losses into its record; the per-particle gather then sums them in a fixed
// order. No entry is written by two threads, so results do not depend on the thread count.
#include "dem/contact_force.hpp"
#include "dem/integrator.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/world.hpp"

namespace drumroll::dem {

void World::compute_pair_contacts(double dt_history) {
  const ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  const std::int64_t n = static_cast<std::int64_t>(particles_.size());
  const ContactLaw& law = pp_law_;
  const double h = 0.5 * dt_history;  // f and torque still hold the forces of t(n) here

#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 xi = s.x[i], vi = s.v[i], wi = s.omega[i];
    const Vec3 vi_end = vi + h * pr.inv_mass[i] * s.f[i];
    const Vec3 wi_end = wi + h * angular_acceleration(pr, s, i);
    const double ri = pr.bound_radius[i];
    for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k) {
      const std::int32_t j = nlist_.partner[k];
      ContactHistory& hist = pair_history_[k];
      PairRecord& rec = pair_record_[k];
      ContactGeometry g;
      const bool touching = sphere_sphere(xi, ri, s.x[j], pr.bound_radius[j], g);
      if (!touching) {
        // A contact that has just opened releases its tangential spring: that energy is lost.
        rec = PairRecord{};
        rec.e_sliding = tangential_elastic_energy(law, hist.xi);
        hist = ContactHistory{};
        continue;
      }
      const Vec3 arm_i = g.point - xi, arm_j = g.point - s.x[j];
      const Vec3 v_half = vi + wi.cross(arm_i) - s.v[j] - s.omega[j].cross(arm_j);
      const Vec3 vj_end = s.v[j] + h * pr.inv_mass[j] * s.f[j];
      const Vec3 wj_end = s.omega[j] + h * angular_acceleration(pr, s, j);
      const Vec3 v_end = vi_end + wi_end.cross(arm_i) - vj_end - wj_end.cross(arm_j);
      const double m_eff = 1.0 / (pr.inv_mass[i] + pr.inv_mass[j]);
      const ContactResult c = contact_force(law, g, v_half, v_end, m_eff, dt_history, hist.xi);
      hist.overlap = g.overlap;
      rec.force = c.force;
      rec.point = g.point;
      rec.e_normal = c.e_normal;
      rec.e_tangential = c.e_tangential;
      rec.e_sliding = c.e_sliding;
    }
  }
}

}  // namespace drumroll::dem
