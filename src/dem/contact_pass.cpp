// The contact pass of a step, in three stages that World::step lists: prepare the grains (forces
// from gravity, super-quadric bodies and motion records), evaluate the ranges of grains (each
// range's pairs, then its wall contacts, while its grains are still in cache) on the slab
// schedule (slab_schedule.hpp), and sum the walls' loads. Every grain's contributions arrive in
// the same order whatever the thread count.
#include "dem/contact_pass.hpp"

#include <omp.h>

namespace drumroll::dem {

ContactPass::ContactPass(World& world, double dt_history)
    : w_(world), s_(world.particles_.state), pr_(world.particles_.props), diss_(world.particles_.energy.dissipated),
      law_(world.pp_terms_), dt_(world.settings_.dt), dt_history_(dt_history),
      carry_(world.settings_.carry.steps > 0 && dt_history > 0) {}

void ContactPass::walls(std::int64_t first, std::int64_t end, Vec3* force, Vec3* torque) {
  for (std::int64_t i = first; i < end; ++i)
    if (w_.wall_list_.start[i] != w_.wall_list_.start[i + 1])
      w_.wall_contacts_of(i, dt_history_, s_.f[i], s_.torque[i], force, torque);
}

void World::prepare_contact_pass(bool reset_forces) {
  ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  const std::int64_t n = static_cast<std::int64_t>(particles_.size());
  const Vec3 gravity = settings_.gravity;
  wall_direction_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    wall_direction_[w] = wall.direction_to_world(wall.kind == WallKind::Plane ? wall.plane.normal : Vec3::UnitZ());
  }
  if (!reset_forces && !has_superquadrics_) return;
  if (has_superquadrics_) sq_bodies_.resize(n), motion_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (reset_forces) {
      s.f[i] = pr.mass[i] * gravity;
      s.torque[i] = Vec3::Zero();
    }
    if (has_superquadrics_) {
      sq_bodies_[i] = superquadric_body(particles_, i);
      motion_[i] = motion_from_arrays(i);
    }
  }
}

double World::contact_pass(double dt_history) {
  ContactPass pass(*this, dt_history);
  schedule_.plan(nlist_, omp_get_max_threads());
  const std::int64_t runs = schedule_.runs();
  // Each range's loads on the walls go to its own slot, summed in a fixed order at the end.
  const std::size_t nw = walls_.size();
  wall_slot_force_.assign(2 * runs * nw, Vec3::Zero());
  wall_slot_torque_.assign(2 * runs * nw, Vec3::Zero());
  auto evaluate_run = [&](std::int64_t r, int phase, std::int64_t& failures, double& wall_seconds) {
    std::int64_t first, end;
    schedule_.grains(nlist_, r, phase, first, end);
    if (has_superquadrics_) pass.mixed_pairs(first, end, failures);
    else pass.sphere_pairs(first, end);
    const double walls_start = omp_get_wtime();
    const std::size_t slot = static_cast<std::size_t>(phase * runs + r) * nw;  // data(): valid with no walls
    pass.walls(first, end, wall_slot_force_.data() + slot, wall_slot_torque_.data() + slot);
    wall_seconds += omp_get_wtime() - walls_start;
  };
  std::int64_t failures = 0;
  double wall_seconds = 0;
  int threads_used = 1;
#pragma omp parallel reduction(+ : failures, wall_seconds)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
#pragma omp single nowait
    threads_used = threads;
    schedule_.assign(t, threads);
    for (int phase = 0; phase < 2; ++phase) {
#pragma omp barrier
      for (std::int64_t r; (r = schedule_.take(phase, t)) >= 0;) {
        const double start = omp_get_wtime();
        evaluate_run(r, phase, failures, wall_seconds);
        schedule_.record(phase, r, omp_get_wtime() - start);
      }
    }
  }
  sq_failures_ += failures;
  return wall_seconds / threads_used;
}

void World::sum_wall_loads() {
  const std::size_t nw = walls_.size();
  const std::size_t slots = nw > 0 ? wall_slot_force_.size() / nw : 0;
  for (std::size_t w = 0; w < nw; ++w) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (std::size_t slot = 0; slot < slots; ++slot)
      force += wall_slot_force_[slot * nw + w], torque += wall_slot_torque_[slot * nw + w];
    walls_[w].force = force;
    walls_[w].torque = torque;
  }
}

}  // namespace drumroll::dem
