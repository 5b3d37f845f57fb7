#include "run/check.hpp"

#include <omp.h>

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
      f.lower_bound = scene.needs_settling;
      r.forecast = f;
    }
  }
  return r;
}

}  // namespace drumroll
