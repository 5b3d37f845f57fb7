#include "dem/world.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "dem/contact_force.hpp"
#include "dem/integrator.hpp"

namespace drumroll::dem {

World::World(Particles particles, std::vector<Wall> walls, const ContactLaw& particle_law,
             const ContactLaw& wall_law, const WorldSettings& settings)
    : particles_(std::move(particles)), walls_(std::move(walls)), pp_law_(particle_law),
      pw_law_(wall_law), pp_terms_(particle_law), pw_terms_(wall_law), settings_(settings) {
  if (!(settings_.dt > 0)) throw std::invalid_argument("time step must be positive");
  has_superquadrics_ = !particles_.all_spheres();
  if (settings_.skin <= 0) {
    // Default skin: a fifth of the largest grain's bounding diameter.
    settings_.skin = 0.4 * std::max(particles_.max_bound_radius(), 1e-6);
  }
  for (Wall& w : walls_)
    if (w.kind == WallKind::Mesh && w.mesh)
      std::const_pointer_cast<TriangleMesh>(w.mesh)->build_grid(particles_.max_bound_radius() + settings_.skin);
}

double World::height_of(const Vec3& x) const {
  const double g = settings_.gravity.norm();
  return g > 0 ? -settings_.gravity.dot(x) / g : 0.0;
}

void World::choose_reference_height() {
  if (reference_set_) return;
  double lowest = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double h = height_of(particles_.state.x[i]) - particles_.props.bound_radius[i];
    lowest = (i == 0) ? h : std::min(lowest, h);
  }
  reference_height_ = lowest;
}

void World::initialize() {
  choose_reference_height();
  rebuild_contacts();
  compute_forces(0.0, true);
  initial_energy_ = energy().mechanical();
  initialized_ = true;
}

Particles World::take_particles() {
  Particles out = std::move(particles_);
  particles_ = Particles{};
  rebuild_contacts();
  compute_forces(0.0, true);
  initial_energy_ = energy().mechanical();
  return out;
}

void World::restart_clock_and_ledger() {
  time_ = 0.0;
  steps_ = 0;
  const std::int64_t rebuilds = profile_.rebuilds;
  profile_ = Profile{};
  profile_.rebuilds = rebuilds;  // keeps the spatial-sort cadence
  for (auto& d : particles_.energy.dissipated) std::fill(d.begin(), d.end(), 0.0);
  std::fill(particles_.energy.wall_work.begin(), particles_.energy.wall_work.end(), 0.0);
  choose_reference_height();
  initial_energy_ = energy().mechanical();
}

void World::step() { steps(1); }

// Velocity-Verlet steps. The phases of one, in order:
void World::steps(std::int64_t n) {
  if (!initialized_) initialize();
  const double dt = settings_.dt;
  for (std::int64_t k = 0; k < n; ++k) {
    double max_speed = 0;
    {
      // v(n+1/2), x(n+1), q(n+1), the step before's closing kick first unless this is the first
      // of the n; forces and torques left at the grains' weights and zero.
      ScopedTimer t(profile_.integrate);
      max_speed = k == 0 ? kick_drift(particles_, dt, settings_.sphere_orientation, settings_.gravity)
                         : kick_then_kick_drift(particles_, dt, settings_.sphere_orientation, settings_.gravity);
    }
    {
      ScopedTimer t(profile_.walls_move);
      advance_walls();  // walls with a constant twist move to t(n+1)
    }
    {
      ScopedTimer t(profile_.neighbors);
      if (contacts_stale(max_speed)) rebuild_contacts();
    }
    compute_forces(dt, false);  // contacts at x(n+1) with v(n+1/2); losses of the step into the ledger:
                                // prepare_contact_pass, contact_pass, sum_wall_loads
    time_ += dt;
    ++steps_;
  }
  if (n > 0) {
    ScopedTimer t(profile_.integrate);
    kick(particles_, dt);  // v(n+1) of the last step
  }
}

// The wall contacts are evaluated inside the contact pass, range by range: their phase in the
// profile is their threads' time over the threads and the sum of their loads, the pair phase the
// rest of the pass.
void World::compute_forces(double dt_history, bool reset_forces) {
  const double start = omp_get_wtime();
  prepare_contact_pass(reset_forces);
  const double wall_share = contact_pass(dt_history);
  const double sum_start = omp_get_wtime();
  sum_wall_loads();
  const double sum_time = omp_get_wtime() - sum_start;
  profile_.wall_contacts += wall_share + sum_time;
  profile_.pair_contacts += sum_start - start - wall_share;
}

void World::advance_walls() {
  for (Wall& w : walls_)
    if (!w.externally_driven) w.advance(settings_.dt);
}

bool World::contacts_stale(double max_speed) {
  // Between exact checks, no pair can have closed its gap by more than 2 v_max dt per step (each
  // grain drifts dt |v(n+1/2)| <= dt v_max), and no grain its gap to a wall by more than
  // (v_max + wall surface speed) dt. The exact check bounds the closing since the build; these
  // bound what came after it.
  const double dt = settings_.dt;
  double wall_speed = 0;
  const double reach = 1e3;  // grains within a kilometre of a wall origin: a safe bound
  for (const Wall& w : walls_) wall_speed = std::max(wall_speed, w.surface_speed_bound(reach));
  pair_growth_ += 2.0 * max_speed * dt;
  wall_growth_ += (max_speed + wall_speed) * dt;
  if (pair_growth_ < pair_margin_ && wall_growth_ < wall_margin_) return false;
  double pair_metric = 0, wall_metric = 0;
  if (contacts_stale_exact(pair_metric, wall_metric)) return true;
  pair_margin_ = settings_.skin - pair_metric, wall_margin_ = settings_.skin - wall_metric;
  pair_growth_ = wall_growth_ = 0;
  return false;
}

bool World::contacts_stale_exact(double& pair_metric, double& wall_metric) const {
  // Pairs: stale once two grains may have closed their gap by more than the skin (see
  // NeighborList::stale). Walls: once a grain's gap key moved by more than the skin.
  pair_metric = nlist_.closing_bound(particles_.state.x);
  if (pair_metric > settings_.skin) return true;
  const auto& x = particles_.state.x;
  const std::int64_t n = static_cast<std::int64_t>(x.size());
  wall_metric = 0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const GapKeyFrame key(walls_[w]);
    const auto& built = wall_list_.key_at_build[w];
    double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::int64_t i = 0; i < n; ++i) worst = std::max(worst, (key(x[i]) - built[i]).squaredNorm());
    wall_metric = std::max(wall_metric, std::sqrt(worst));
  }
  return wall_metric > settings_.skin;
}

void World::sort_particles_spatially(std::vector<std::int32_t>& old_of_new) {
  sort_grid_.build(particles_.state.x, 2.0 * particles_.max_bound_radius() + settings_.skin,
                   std::max<std::size_t>(8 * particles_.size(), 4096));
  old_of_new = sort_grid_.sorted();  // particles in cell order
  particles_.permute(old_of_new);
  ++profile_.sorts;
}

void World::rebuild_contacts() {
  ++profile_.rebuilds;
  const std::size_t n = particles_.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!particles_.state.x[i].allFinite()) {
      throw InstabilityError("grain " + std::to_string(particles_.props.id[i]) + " has a non-finite position at t = " +
                             std::to_string(time_) + " s (step " + std::to_string(steps_) + ")");
    }
  // Sorting at every rebuild is what lets the pair loop run in slabs (neighbor_list.hpp); it also
  // keeps neighbours close in memory. It costs one pass over the particle arrays.
  std::vector<std::int32_t> old_of_new(n);
  std::iota(old_of_new.begin(), old_of_new.end(), 0);
  const bool sorted = n > 1;
  if (sorted) sort_particles_spatially(old_of_new);

  // Pair list, carrying each live contact's history over to its new entry. Every entry is
  // written once, carried or fresh, into arrays kept from the rebuild before.
  std::swap(nlist_, previous_nlist_);
  std::swap(pair_history_, previous_history_);
  std::swap(pair_warm_, previous_warm_);
  const NeighborList& old = previous_nlist_;
  const std::vector<ContactHistory>& old_history = previous_history_;
  const std::vector<SuperquadricWarmStart>& old_warm = previous_warm_;
  nlist_.build(particles_.state.x, particles_.props.bound_radius, settings_.skin, sorted ? &sort_grid_ : nullptr);
  const std::size_t entries = nlist_.entries();
  pair_history_.resize(entries);
  pair_active_.resize(entries);
  pair_warm_.resize(has_superquadrics_ ? entries : 0);
  // An entry of the old list exists only if the old list covers these grains.
  const bool carry = !old_history.empty() && old.start.size() == n + 1;
  const bool carry_warm = carry && has_superquadrics_ && old_warm.size() == old_history.size();
  const auto& x = particles_.state.x;
  const auto& q = particles_.state.q;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k) {
      const std::int32_t j = nlist_.partner[k];
      const std::int32_t a = old_of_new[i], b = old_of_new[j];
      const std::int64_t ko = !carry ? -1 : (a < b) ? old.find(a, b) : old.find(b, a);
      if (ko < 0) {
        pair_history_[k] = ContactHistory{};
        pair_active_[k] = PairActivity::Apart;
        if (has_superquadrics_) pair_warm_[k] = SuperquadricWarmStart{};
        continue;
      }
      pair_history_[k] = old_history[ko];
      if (a > b) pair_history_[k].xi = -pair_history_[k].xi;  // seen from the other grain
      pair_active_[k] = activity_of(pair_history_[k]);
      if (!has_superquadrics_) continue;
      const SuperquadricWarmStart w = carry_warm ? old_warm[ko] : SuperquadricWarmStart{};
      pair_warm_[k] = a > b ? warm_start_seen_from_other_grain(w, x[i], q[i], x[j], q[j]) : w;
    }
  }
  build_wall_candidates(old_of_new);
  pair_margin_ = wall_margin_ = settings_.skin;
  pair_growth_ = wall_growth_ = 0;
}

void World::mark_active_pairs() {
  pair_active_.resize(pair_history_.size());
  for (std::size_t k = 0; k < pair_history_.size(); ++k) pair_active_[k] = activity_of(pair_history_[k]);
}

EnergyTotals World::energy() const {
  EnergyTotals e;
  const ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  const std::size_t n = particles_.size();
  e.kinetic_translational = deterministic_sum(n, [&](std::size_t i) {
    return 0.5 * pr.mass[i] * s.v[i].squaredNorm();
  });
  e.kinetic_rotational = deterministic_sum(n, [&](std::size_t i) {
    const Vec3 wb = s.q[i].conjugate() * s.omega[i];
    return 0.5 * wb.dot(pr.inertia[i].cwiseProduct(wb));
  });
  const double g = settings_.gravity.norm();
  e.potential = deterministic_sum(n, [&](std::size_t i) {
    return pr.mass[i] * g * (height_of(s.x[i]) - reference_height_);
  });
  e.elastic_normal = deterministic_sum(pair_history_.size(), [&](std::size_t k) {
    return normal_elastic_energy(pp_terms_, pair_history_[k].overlap);
  }) + deterministic_sum(wall_list_.history.size(), [&](std::size_t k) {
    return normal_elastic_energy(pw_terms_, wall_list_.history[k].overlap);
  });
  e.elastic_tangential = deterministic_sum(pair_history_.size(), [&](std::size_t k) {
    return tangential_elastic_energy(pp_terms_, pair_history_[k].xi);
  }) + deterministic_sum(wall_list_.history.size(), [&](std::size_t k) {
    return tangential_elastic_energy(pw_terms_, wall_list_.history[k].xi);
  });
  for (int c = 0; c < kDissipationChannels; ++c) {
    const auto& d = particles_.energy.dissipated[c];
    e.dissipated[c] = deterministic_sum(n, [&](std::size_t i) { return d[i]; });
  }
  const auto& w = particles_.energy.wall_work;
  e.wall_work = deterministic_sum(n, [&](std::size_t i) { return w[i]; });
  return e;
}

double World::balance_error() const {
  const EnergyTotals e = energy();
  const double scale = std::max({std::abs(initial_energy_), e.dissipated_total(), std::abs(e.wall_work), 1e-300});
  return e.residual(initial_energy_) / scale;
}

std::size_t World::pair_contacts() const {
  return static_cast<std::size_t>(std::count_if(pair_history_.begin(), pair_history_.end(),
                                                [](const ContactHistory& h) { return h.overlap > 0; }));
}

std::size_t World::wall_contacts() const {
  return static_cast<std::size_t>(std::count_if(wall_list_.history.begin(), wall_list_.history.end(),
                                                [](const ContactHistory& h) { return h.overlap > 0; }));
}

double World::max_overlap_ratio() const {
  double worst = 0;
  const auto& r = particles_.props.bound_radius;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    for (std::int32_t k = nlist_.start[i]; k < nlist_.start[i + 1]; ++k)
      worst = std::max(worst, pair_history_[k].overlap / std::min(r[i], r[nlist_.partner[k]]));
    for (std::int32_t k = wall_list_.start[i]; k < wall_list_.start[i + 1]; ++k)
      worst = std::max(worst, wall_list_.history[k].overlap / r[i]);
  }
  return worst;
}

}  // namespace drumroll::dem
