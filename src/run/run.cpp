#include "run/run.hpp"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "coupling/motion_factory.hpp"
#include "io/run_output.hpp"
#include "run/progress.hpp"
#include "run/scene.hpp"
#include "run/summary.hpp"
#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  SignalGuard() {
    g_signal.store(0);
    old_int = std::signal(SIGINT, on_signal);
    old_term = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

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

// Per-particle losses since the previous series sample, as rates for the snapshots.
struct ParticleRates {
  std::vector<double> normal_prev, tangential_prev;
  double t_prev = 0;

  static double normal(const dem::Particles& p, std::size_t i) {
    return p.energy.dissipated[dem::kNormalDashpotPP][i] + p.energy.dissipated[dem::kNormalDashpotPW][i];
  }
  static double tangential(const dem::Particles& p, std::size_t i) {
    const auto& d = p.energy.dissipated;
    return d[dem::kTangentialDashpotPP][i] + d[dem::kSlidingPP][i] + d[dem::kTangentialDashpotPW][i] + d[dem::kSlidingPW][i];
  }
  // The solver reorders particles: keep the previous values by id.
  void remember(const dem::Particles& p, double t) {
    normal_prev.assign(p.size(), 0), tangential_prev.assign(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      normal_prev[p.props.id[i]] = normal(p, i);
      tangential_prev[p.props.id[i]] = tangential(p, i);
    }
    t_prev = t;
  }
  io::ParticleFields fields(const dem::Particles& p, double t) const {
    io::ParticleFields f;
    f.dissipation_rate_normal.assign(p.size(), 0), f.dissipation_rate_tangential.assign(p.size(), 0);
    const double span = t - t_prev;
    if (span <= 0 || normal_prev.size() != p.size()) return f;
    for (std::size_t i = 0; i < p.size(); ++i) {
      f.dissipation_rate_normal[i] = (normal(p, i) - normal_prev[p.props.id[i]]) / span;
      f.dissipation_rate_tangential[i] = (tangential(p, i) - tangential_prev[p.props.id[i]]) / span;
    }
    return f;
  }
};

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::ostream& log = std::cerr;
  std::ostringstream silent;
  std::ostream& info = options.quiet ? static_cast<std::ostream&>(silent) : log;
  const double wall_start = omp_get_wtime();

  RunResult result;
  result.out_dir = !options.out_dir.empty() ? options.out_dir
                   : !s.output.dir.empty()  ? s.output.dir
                                            : "out/" + s.name;
  info << "drumroll " << DRUMROLL_VERSION << ": " << s.file << " -> " << result.out_dir << " ("
       << omp_get_max_threads() << " threads)\n";

  const auto pose = coupling::initial_container_pose(s);
  Scene scene = build_scene(s, pose, info);
  dem::World& world = *scene.world;
  auto motion = coupling::make_container_motion(s, world, scene.container_wall, info);

  const auto columns = series_columns(motion != nullptr);
  io::RunOutput out(result.out_dir, columns,
                    {{"scenario", s.name}, {"scenario_file", s.file}, {"drumroll_version", DRUMROLL_VERSION}});
  SummaryBuilder summary(s, scene, world);
  std::unique_ptr<coupling::ContainerLog> container_log;
  if (motion) {
    container_log = std::make_unique<coupling::ContainerLog>(
        &out.add_table("container", {"t", "x", "y", "angle", "vx", "vy", "omega"}), s.stop, world.dt());
    const coupling::ContainerSample c0 = motion->sample();
    container_log->record(world.time(), c0);
    summary.set_container(container_log.get(), motion->mass(), motion->inertia(), c0.kinetic + c0.potential);
  }

  const double dt = world.dt();
  const std::int64_t total_steps = static_cast<std::int64_t>(std::llround(s.simulation.t_end / dt));
  const std::int64_t series_every = std::max<std::int64_t>(1, std::llround(s.output.series_every / dt));
  const std::int64_t snapshot_every =
      s.output.snapshot_every > 0 ? std::max<std::int64_t>(1, std::llround(s.output.snapshot_every / dt)) : 0;

  ParticleRates rates;
  double prev_t = 0, prev_dn = 0, prev_dt = 0;
  double worst_error = 0;
  auto sample = [&]() -> std::optional<std::string> {
    dem::ScopedTimer timer(world.profile().ledger);
    const dem::EnergyTotals e = world.energy();
    const double t = world.time();
    const double span = t - prev_t;
    const double pn = span > 0 ? (e.dissipated_normal() - prev_dn) / span : 0.0;
    const double pt = span > 0 ? (e.dissipated_tangential() - prev_dt) / span : 0.0;
    prev_t = t, prev_dn = e.dissipated_normal(), prev_dt = e.dissipated_tangential();
    const double err = world.balance_error();
    const double overlap = world.max_overlap_ratio();
    std::vector<double> row = {t, e.kinetic(), e.kinetic_rotational, e.potential, e.elastic(),
                               e.dissipated_normal(), e.dissipated_tangential(),
                               e.dissipated[dem::kSlidingPP] + e.dissipated[dem::kSlidingPW],
                               e.dissipated[dem::kNormalDashpotPP] + e.dissipated[dem::kTangentialDashpotPP] + e.dissipated[dem::kSlidingPP],
                               e.dissipated[dem::kNormalDashpotPW] + e.dissipated[dem::kTangentialDashpotPW] + e.dissipated[dem::kSlidingPW],
                               pn, pt, static_cast<double>(world.pair_contacts() + world.wall_contacts()),
                               e.wall_work, err, overlap};
    if (motion) {
      const coupling::ContainerSample c = motion->sample();
      row.insert(row.end(), {c.x, c.y, c.angle, c.vx, c.vy, c.omega, c.kinetic, c.potential,
                             c.dissipated_rigid, summary.system_balance_error(e, c)});
    }
    out.append_series(row);
    rates.remember(world.particles(), t);
    worst_error = std::max(worst_error, std::abs(err));
    // The stability watch: energy appearing from nowhere, non-finite state, grains interpenetrating.
    std::ostringstream why;
    if (!std::isfinite(e.kinetic()) || !std::isfinite(e.potential))
      why << "the state became non-finite (NaN or Inf)";
    else if (std::abs(err) > s.simulation.instability_threshold)
      why << "the energy balance error reached " << 100 * err << " % (threshold "
          << 100 * s.simulation.instability_threshold << " %)";
    else if (overlap > 0.5)
      why << "an overlap reached " << 100 * overlap << " % of a grain radius";
    if (why.str().empty()) return std::nullopt;
    why << " at t = " << t << " s, step " << world.steps() << "; the time step " << dt << " s is "
        << dt / scene.limits.critical << " x the critical step " << scene.limits.critical
        << " s: reduce simulation.dt (or dt_fraction)";
    return why.str();
  };

  SignalGuard signals;
  Progress progress(s.output.progress_every, options.quiet);
  const double loop_start = omp_get_wtime();
  std::optional<std::string> trouble = sample();
  if (snapshot_every > 0) out.write_snapshot(world.time(), world.particles(), rates.fields(world.particles(), world.time()));
  try {
    for (std::int64_t n = 0; n < total_steps && !trouble; ++n) {
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->before_step(world);
      }
      world.step();
      if (motion) {
        dem::ScopedTimer t(world.profile().coupling);
        motion->after_step(world);
        container_log->record(world.time(), motion->sample());
      }
      const std::int64_t k = world.steps();
      if (k % series_every == 0 || k == total_steps) trouble = sample();
      if (snapshot_every > 0 && k % snapshot_every == 0) {
        dem::ScopedTimer t(world.profile().output);
        out.write_snapshot(world.time(), world.particles(), rates.fields(world.particles(), world.time()));
      }
      progress.update(world.time(), s.simulation.t_end, k, world.particles().size());
      if (g_signal.load() != 0) {
        result.status = RunStatus::Interrupted;
        result.message = std::string("interrupted by signal ") + std::to_string(g_signal.load()) +
                         " at t = " + std::to_string(world.time()) + " s";
        break;
      }
      if (motion) {
        if (std::string why = motion->end_reason(); !why.empty()) {
          result.status = RunStatus::Stopped;
          result.message = why;
          break;
        }
      }
      if (container_log && container_log->stopped() && s.stop.end_run) {
        result.status = RunStatus::Stopped;
        result.message = "the container stopped";
        break;
      }
    }
  } catch (const dem::InstabilityError& e) {
    trouble = std::string(e.what()) + "; the time step " + std::to_string(dt) + " s is " +
              std::to_string(dt / scene.limits.critical) + " x the critical step";
  }
  const double loop_time = omp_get_wtime() - loop_start;
  if (trouble) {
    result.status = RunStatus::Unstable;
    result.message = "unstable: " + *trouble;
    log << "drumroll: " << result.message << "\n";
  }
  {
    dem::ScopedTimer t(world.profile().output);
    out.write_final(world.time(), world.particles(), rates.fields(world.particles(), world.time()));
  }
  if (container_log) container_log->write_kinematics_csv(result.out_dir + "/kinematics.csv");
  out.close();
  summary.write(result.out_dir + "/summary.json", result, {loop_time, omp_get_wtime() - wall_start}, worst_error);
  progress.finish();
  summary.print(info, result);
  if (options.profile) print_profile(log, world.profile(), loop_time, world.steps(), world.particles().size());
  return result;
}

}  // namespace drumroll
