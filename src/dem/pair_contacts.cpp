// Particle-particle contacts. Each entry (i, j > i) of the neighbour list is evaluated once and
// its force, torques and losses are added to both grains directly. Runs of slabs that share no
// grain go in parallel (see neighbor_list.hpp): no grain is written by two threads at once, and
// every grain's contributions arrive in the same order whatever the thread count.
#include <algorithm>

#include "dem/contact_force.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/world.hpp"

namespace drumroll::dem {

void World::compute_pair_contacts(double dt_history) {
  ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  auto& diss = particles_.energy.dissipated;
  const std::int64_t n = static_cast<std::int64_t>(particles_.size());
  const ContactLaw& law = pp_law_;
  const Vec3 gravity = settings_.gravity;

  const double dt = settings_.dt;
  const bool only_spheres = !has_superquadrics_;
  if (has_superquadrics_) sq_bodies_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    s.f[i] = pr.mass[i] * gravity;
    s.torque[i] = Vec3::Zero();
    if (has_superquadrics_) sq_bodies_[i] = superquadric_body(particles_, i);
  }

  // Slabs go in runs of consecutive slabs. First every run but its last slab, the runs in
  // parallel and each swept in order by one thread, so the next slab's grains, loaded as
  // partners, are still in cache when their own turn comes; then the runs' last slabs (each
  // writes into the next run's first slab, and no two of them meet), in parallel. (Two slabs
  // of one phase are never adjacent: runs are at least two slabs long.) The runs
  // depend on the slab count only: every grain's contributions arrive in the same order
  // whatever the thread count.
  const std::int64_t slabs = static_cast<std::int64_t>(nlist_.slab_start.size()) - 1;
  const std::int64_t run = std::clamp<std::int64_t>(slabs / 16, 2, 8);
  const std::int64_t runs = (slabs + run - 1) / run;
  std::int64_t failures = 0;
  for (int phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : failures)
    for (std::int64_t r = 0; r < runs; ++r) {
      // The final run has no next run to write into: all of it goes in the first phase.
      const bool final_run = r == runs - 1;
      const std::int64_t last = std::min(slabs, (r + 1) * run) - 1;
      const std::int64_t first_slab = phase == 0 ? r * run : (final_run ? last + 1 : last);
      const std::int64_t end_slab = (phase == 0 && !final_run) ? last : last + 1;
      for (std::int64_t i = nlist_.slab_start[first_slab]; i < nlist_.slab_start[end_slab]; ++i) {
        const bool sphere_i = pr.shape[i] == ShapeKind::Sphere;
        const Vec3 xi = s.x[i], vi = s.v[i], wi = s.omega[i];
        const Vec3 vi_end = s.v_end[i], wi_end = s.omega_end[i];
        const double ri = pr.bound_radius[i], inv_mi = pr.inv_mass[i];
        Vec3 f = Vec3::Zero(), torque = Vec3::Zero();
        double en = 0, et = 0, es = 0;
        for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k) {
          const std::int32_t j = nlist_.partner[k];
          ContactGeometry g;
          bool touching;
          if (only_spheres || (sphere_i && pr.shape[j] == ShapeKind::Sphere)) {
            touching = sphere_sphere(xi, ri, s.x[j], pr.bound_radius[j], g);
          } else {
            SuperquadricWarmStart& warm = pair_warm_[k];
            const double reach = ri + pr.bound_radius[j];
            if ((s.x[j] - xi).squaredNorm() >= reach * reach) {
              // Bounding spheres apart. The slack is not kept up to date meanwhile, so it is
              // void; the bound it would take from the spheres is ~0 where they start to overlap.
              if (warm.slack != 0) warm.slack = 0;
              touching = false;
            } else if (warm.slack > 0 &&
                       (warm.slack -= separation_loss({xi, vi, wi, ri}, {s.x[j], s.v[j], s.omega[j], pr.bound_radius[j]}, dt)) > 0) {
              touching = false;  // known to be apart: no solve while the margin lasts
            } else {
              const SqResult res = superquadric_pair(sq_bodies_[i], sq_bodies_[j], warm, g);
              failures += (res == SqResult::Failed);
              touching = res == SqResult::Touching;
            }
          }
          ContactHistory& hist = pair_history_[k];
          if (!touching) {
            if (hist.overlap > 0 || hist.xi.squaredNorm() > 0) {
              // A contact that has just opened releases its tangential spring: that energy is lost.
              const double released = 0.5 * tangential_elastic_energy(law, hist.xi);
              es += released;
              diss[kSlidingPP][j] += released;
              hist = ContactHistory{};
            }
            continue;
          }
          const Vec3 arm_i = g.point - xi, arm_j = g.point - s.x[j];
          const Vec3 v_half = vi + wi.cross(arm_i) - s.v[j] - s.omega[j].cross(arm_j);
          const Vec3 v_end = vi_end + wi_end.cross(arm_i) - s.v_end[j] - s.omega_end[j].cross(arm_j);
          if (hist.damping == 0.0) hist.damping = normal_damping(law, 1.0 / (inv_mi + pr.inv_mass[j]));
          const ContactResult c = contact_force(law, g, v_half, v_end, hist.damping, dt_history, hist.xi);
          hist.overlap = g.overlap;
          f += c.force;
          torque += arm_i.cross(c.force);
          s.f[j] -= c.force;
          s.torque[j] -= arm_j.cross(c.force);
          // Each pair's loss is shared equally by its two grains.
          en += 0.5 * c.e_normal, et += 0.5 * c.e_tangential, es += 0.5 * c.e_sliding;
          diss[kNormalDashpotPP][j] += 0.5 * c.e_normal;
          diss[kTangentialDashpotPP][j] += 0.5 * c.e_tangential;
          diss[kSlidingPP][j] += 0.5 * c.e_sliding;
        }
        s.f[i] += f;
        s.torque[i] += torque;
        diss[kNormalDashpotPP][i] += en;
        diss[kTangentialDashpotPP][i] += et;
        diss[kSlidingPP][i] += es;
      }
    }
  }
  sq_failures_ += failures;
}

}  // namespace drumroll::dem
