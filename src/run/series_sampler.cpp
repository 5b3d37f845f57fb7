#include "run/series_sampler.hpp"

#include <cmath>
#include <sstream>

namespace drumroll {

namespace {
double normal_loss(const dem::Particles& p, std::size_t i) {
  return p.energy.dissipated[dem::kNormalDashpotPP][i] + p.energy.dissipated[dem::kNormalDashpotPW][i];
}
double tangential_loss(const dem::Particles& p, std::size_t i) {
  const auto& d = p.energy.dissipated;
  return d[dem::kTangentialDashpotPP][i] + d[dem::kSlidingPP][i] + d[dem::kTangentialDashpotPW][i] + d[dem::kSlidingPW][i];
}
}  // namespace

std::vector<std::string> series_columns(bool container) {
  std::vector<std::string> c = {"t", "kinetic_energy", "kinetic_energy_rotational", "potential_energy",
                                "elastic_energy", "dissipated_normal", "dissipated_tangential",
                                "dissipated_sliding", "dissipated_particle_particle",
                                "dissipated_particle_wall", "dissipation_power_normal",
                                "dissipation_power_tangential", "contacts", "work_walls",
                                "balance_error", "max_overlap_ratio"};
  if (container)
    for (const char* k : {"container_x", "container_y", "container_angle", "container_vx", "container_vy",
                          "container_omega", "container_kinetic_energy", "container_potential_energy",
                          "dissipated_rigid", "system_balance_error"})
      c.push_back(k);
  return c;
}

std::optional<std::string> SeriesSampler::sample(const dem::World& world, const coupling::ContainerMotion* motion,
                                                 io::RunOutput& out) {
  const dem::EnergyTotals e = world.energy();
  const double t = world.time();
  const double span = t - prev_t_;
  const double pn = span > 0 ? (e.dissipated_normal() - prev_dn_) / span : 0.0;
  const double pt = span > 0 ? (e.dissipated_tangential() - prev_dt_) / span : 0.0;
  prev_dn_ = e.dissipated_normal(), prev_dt_ = e.dissipated_tangential();  // prev_t_: in remember()
  const double err = world.balance_error();
  const double overlap = world.max_overlap_ratio();
  const auto& d = e.dissipated;
  std::vector<double> row = {t, e.kinetic(), e.kinetic_rotational, e.potential, e.elastic(),
                             e.dissipated_normal(), e.dissipated_tangential(),
                             d[dem::kSlidingPP] + d[dem::kSlidingPW],
                             d[dem::kNormalDashpotPP] + d[dem::kTangentialDashpotPP] + d[dem::kSlidingPP],
                             d[dem::kNormalDashpotPW] + d[dem::kTangentialDashpotPW] + d[dem::kSlidingPW],
                             pn, pt, static_cast<double>(world.pair_contacts() + world.wall_contacts()),
                             e.wall_work, err, overlap};
  if (motion) {
    const coupling::ContainerSample c = motion->sample();
    row.insert(row.end(), {c.x, c.y, c.angle, c.vx, c.vy, c.omega, c.kinetic, c.potential,
                           c.dissipated_rigid, summary_.system_balance_error(e, c)});
  }
  out.append_series(row);
  remember(world.particles(), t);
  worst_error_ = std::max(worst_error_, std::abs(err));
  // The stability watch: energy appearing from nowhere, non-finite state, grains interpenetrating.
  std::ostringstream why;
  if (!std::isfinite(e.kinetic()) || !std::isfinite(e.potential))
    why << "the state became non-finite (NaN or Inf)";
  else if (std::abs(err) > s_.simulation.instability_threshold)
    why << "the energy balance error reached " << 100 * err << " % (threshold "
        << 100 * s_.simulation.instability_threshold << " %)";
  else if (overlap > 0.5)
    why << "an overlap reached " << 100 * overlap << " % of a grain radius";
  if (why.str().empty()) return std::nullopt;
  const double dt = world.dt();
  why << " at t = " << t << " s, step " << world.steps() << "; the time step " << dt << " s is "
      << dt / scene_.limits.critical << " x the critical step " << scene_.limits.critical
      << " s: reduce simulation.dt (or dt_fraction)";
  return why.str();
}

void SeriesSampler::remember(const dem::Particles& p, double t) {
  const std::size_t n = p.size();
  const double span = t - prev_t_;
  const bool have_prev = normal_prev_.size() == n && span > 0;
  normal_rate_.assign(n, 0), tangential_rate_.assign(n, 0);
  normal_prev_.resize(n), tangential_prev_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t id = p.props.id[i];
    const double normal = normal_loss(p, i), tangential = tangential_loss(p, i);
    if (have_prev) {
      normal_rate_[id] = (normal - normal_prev_[id]) / span;
      tangential_rate_[id] = (tangential - tangential_prev_[id]) / span;
    }
    normal_prev_[id] = normal, tangential_prev_[id] = tangential;
  }
  prev_t_ = t;
}

io::ParticleFields SeriesSampler::fields(const dem::Particles& p) const {
  io::ParticleFields f;
  f.dissipation_rate_normal.assign(p.size(), 0), f.dissipation_rate_tangential.assign(p.size(), 0);
  if (normal_rate_.size() != p.size()) return f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    f.dissipation_rate_normal[i] = normal_rate_[p.props.id[i]];
    f.dissipation_rate_tangential[i] = tangential_rate_[p.props.id[i]];
  }
  return f;
}

void SeriesSampler::save_state(restart::StateArchive& a) const {
  a.put("sampler.prev_t", prev_t_), a.put("sampler.prev_dn", prev_dn_), a.put("sampler.prev_dt", prev_dt_);
  a.put("sampler.worst_error", worst_error_);
  a.put("sampler.normal_prev", normal_prev_), a.put("sampler.tangential_prev", tangential_prev_);
  a.put("sampler.normal_rate", normal_rate_), a.put("sampler.tangential_rate", tangential_rate_);
}

void SeriesSampler::restore_state(const restart::StateArchive& a) {
  prev_t_ = a.real("sampler.prev_t"), prev_dn_ = a.real("sampler.prev_dn"), prev_dt_ = a.real("sampler.prev_dt");
  worst_error_ = a.real("sampler.worst_error");
  normal_prev_ = a.real_array("sampler.normal_prev"), tangential_prev_ = a.real_array("sampler.tangential_prev");
  // Checkpoints written before the rates were kept lack them: snapshots until the next sample
  // after such a resume show zero rates.
  normal_rate_.clear(), tangential_rate_.clear();
  if (!a.reals.count("sampler.normal_rate")) return;
  normal_rate_ = a.real_array("sampler.normal_rate"), tangential_rate_ = a.real_array("sampler.tangential_rate");
}

}  // namespace drumroll
