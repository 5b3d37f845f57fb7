#include "run/check.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "run/run_scene.hpp"

namespace drumroll {

namespace {

struct Burst {
  std::int64_t steps = 0;
  double seconds = 0;
  bool unstable = false;
  std::string why;
};

// Steps the assembled scene (with its container motion) for about `seconds` of wall clock,
// after two steps that build the neighbour list, and times it.
Burst timed_burst(dem::World& world, coupling::ContainerMotion* motion, double seconds) {
  Burst b;
  auto step = [&] {
    if (motion) motion->before_step(world);
    world.step();
    if (motion) motion->after_step(world);
  };
  try {
    for (int k = 0; k < 2; ++k) step();
    const double t0 = omp_get_wtime();
    while (b.steps < 3 || (omp_get_wtime() - t0 < seconds && b.steps < 100000)) step(), ++b.steps;
    b.seconds = omp_get_wtime() - t0;
  } catch (const dem::InstabilityError& e) {
    b.unstable = true, b.why = e.what();
  }
  return b;
}

// The scene's grains on a lattice, for timing what contacts add once the bed has settled: a
// generated bed is timed as generated, loose, with almost no contacts, while the run spends its
// steps on the packed bed. Every grain keeps its shape, scaled to the largest bounding radius
// (a contact's cost depends on the shapes, not the sizes), on a body-centred cubic lattice:
// `spacing` 1 puts each in contact with its 8 nearest neighbours (a settled random packing has
// about 6 contacts and more pairs within a neighbour skin), 1.5 leaves none; at rest, without
// gravity or walls.
std::unique_ptr<dem::World> lattice_probe(const dem::World& world, const Scenario& s, double spacing) {
  dem::Particles p = world.particles();
  const std::size_t n = p.size();
  const double rb = *std::max_element(p.props.bound_radius.begin(), p.props.bound_radius.end());
  const double a = 4.0 * rb * spacing * (1.0 - 1e-4) / std::sqrt(3.0);  // at 1: neighbours 1e-4 into contact
  const auto cells = static_cast<std::size_t>(std::ceil(std::cbrt(0.5 * static_cast<double>(n))));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = i / 2, corner = i % 2;
    const Vec3 at(static_cast<double>(c % cells), static_cast<double>((c / cells) % cells), static_cast<double>(c / (cells * cells)));
    p.state.x[i] = a * (at + Vec3::Constant(0.5 * static_cast<double>(corner)));
    p.state.v[i] = p.state.v_end[i] = p.state.omega[i] = p.state.omega_end[i] = Vec3::Zero();
    p.props.half_axes[i] *= rb / p.props.bound_radius[i];
    p.props.bound_radius[i] = rb;
  }
  dem::WorldSettings ws = world.settings();
  ws.gravity = Vec3::Zero();
  auto probe = std::make_unique<dem::World>(std::move(p), std::vector<dem::Wall>{}, s.particle_law, s.wall_law, ws);
  probe->initialize();
  return probe;
}

}  // namespace

CheckReport check_scenario(const Scenario& s, const CheckOptions& options, std::ostream& log) {
  CheckReport r;
  r.file = s.file;
  RunScene rs = prepare_scene(s, {nullptr, false, {}}, log);  // as `run` prepares it, but for settling
  dem::World& world = *rs.scene.world;
  const Scene& scene = rs.scene;
  const OutputSchedule& schedule = rs.schedule;
  coupling::ContainerMotion* motion = rs.motion.get();
  r.grains = rs.fill.grains, r.spheres = rs.fill.spheres, r.fill_mass = rs.fill.mass;
  r.superquadrics = r.grains - r.spheres;
  r.stepped_grains = world.particles().size();  // a frozen fill has left the DEM world
  r.notes = schedule.notes;
  if (motion) {
    r.container = true, r.motion = s.motion.mode;
    r.container_mass = motion->mass(), r.container_inertia = motion->inertia();
  }
  r.dt = world.dt(), r.critical_dt = scene.limits.critical, r.contact_duration = scene.limits.contact_duration;
  r.t_end = s.simulation.t_end, r.steps = schedule.total_steps;
  r.settle_steps = scene.needs_settling ? static_cast<std::int64_t>(std::ceil(s.population.settle_time / world.dt())) : 0;
  r.settle_time = scene.needs_settling ? s.population.settle_time : 0;
  r.particle_steps = static_cast<double>(r.stepped_grains) * static_cast<double>(r.steps + r.settle_steps);
  r.may_end_early = motion && s.stop.end_run;

  if (options.burst_seconds > 0 && r.stepped_grains > 0) {
    const Burst b = timed_burst(world, motion, options.burst_seconds);
    if (b.unstable) {
      r.unstable = true, r.unstable_why = b.why, r.unstable_within_steps = b.steps + 2;
    } else {
      CheckForecast f;
      f.steps = b.steps, f.seconds = b.seconds, f.threads = omp_get_max_threads();
      f.steps_per_second = static_cast<double>(b.steps) / b.seconds;
      f.particle_steps_per_second = f.steps_per_second * static_cast<double>(r.stepped_grains);
      f.run_seconds = static_cast<double>(r.steps + r.settle_steps) / f.steps_per_second;
      if (scene.needs_settling) {
        // What contacts add to a step: the same grains packed and spread apart, timed alike. The
        // time loop runs on the packed bed; settling goes from the loose bed to it, and is counted
        // with half the addition.
        const Burst packed = timed_burst(*lattice_probe(world, s, 1.0), nullptr, options.burst_seconds);
        const Burst apart = timed_burst(*lattice_probe(world, s, 1.5), nullptr, options.burst_seconds);
        if (!packed.unstable && !apart.unstable && packed.steps > 0 && apart.steps > 0) {
          const double added = std::max(0.0, packed.seconds / static_cast<double>(packed.steps) -
                                                 apart.seconds / static_cast<double>(apart.steps));
          const double loose_step = 1.0 / f.steps_per_second;
          f.packed_steps_per_second = 1.0 / (loose_step + added);
          f.run_seconds = static_cast<double>(r.steps) * (loose_step + added) +
                          static_cast<double>(r.settle_steps) * (loose_step + 0.5 * added);
        }
      }
      r.forecast = f;
    }
  }
  return r;
}

}  // namespace drumroll
