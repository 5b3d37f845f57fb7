#include "run/check.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

#include "run/run_scene.hpp"
#include "run/settled_sample.hpp"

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

// How long the loose bed's highest grain takes to fall to its lowest one's height [s]: the time
// a generated bed spends loose before it lands (0 without gravity).
double fall_time(const dem::World& world) {
  const Vec3 g = world.settings().gravity;
  if (!(g.norm() > 0) || world.particles().empty()) return 0;
  const Vec3 up = -g.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& x : world.particles().state.x) lo = std::min(lo, x.dot(up)), hi = std::max(hi, x.dot(up));
  return std::sqrt(2.0 * (hi - lo) / g.norm());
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
    // The sample is taken before the burst moves the grains, so that it does not depend on how
    // many steps the burst made.
    const bool generated = scene.population.has_value();
    std::optional<SettledSample> sample;
    try {
      if (generated) sample = settle_sample(world, s);
    } catch (const dem::InstabilityError&) {
      sample.reset();  // the burst below says whether the scene itself is unstable
    }
    const double fall = fall_time(world);
    const Burst b = timed_burst(world, motion, options.burst_seconds);
    if (b.unstable) {
      r.unstable = true, r.unstable_why = b.why, r.unstable_within_steps = b.steps + 2;
    } else {
      CheckForecast f;
      f.steps = b.steps, f.seconds = b.seconds, f.threads = omp_get_max_threads();
      f.steps_per_second = static_cast<double>(b.steps) / b.seconds;
      f.particle_steps_per_second = f.steps_per_second * static_cast<double>(r.stepped_grains);
      f.run_seconds = static_cast<double>(r.steps + r.settle_steps) / f.steps_per_second;
      if (sample && sample->tiles) {
        // What contacts add to a step once the bed has settled: the settled sample tiled to the
        // scene's count, timed against the grains held apart, scaled from the tiles' pairs to a
        // large bed's. A generated bed is loose while it falls and settled after: settling (or
        // the time loop, for a bed poured in the run) is counted at the loose rate for the fall.
        // The probes are the forecast's own worlds: one that cannot be built or stepped (a skin
        // too wide to space grains apart by) leaves the forecast at the burst's rate.
        try {
          const Burst tiles = timed_burst(*sample->tiles, nullptr, options.burst_seconds);
          const Burst apart = timed_burst(*grains_apart(world), nullptr, options.burst_seconds);
          if (!tiles.unstable && !apart.unstable && tiles.steps > 0 && apart.steps > 0) {
            const double tiles_added = std::max(0.0, tiles.seconds / static_cast<double>(tiles.steps) -
                                                         apart.seconds / static_cast<double>(apart.steps));
            const double added = sample->pairs_per_grain_tiles > 0
                                     ? tiles_added * sample->pairs_per_grain_bed / sample->pairs_per_grain_tiles
                                     : 0.0;
            const double loose_step = 1.0 / f.steps_per_second, settled_step = loose_step + added;
            const auto fall_steps = static_cast<std::int64_t>(std::ceil(fall / world.dt()));
            const std::int64_t poured = scene.needs_settling ? r.settle_steps : r.steps;
            const std::int64_t loose_steps = std::min(poured, fall_steps);
            f.packed_steps_per_second = 1.0 / settled_step;
            f.run_seconds = static_cast<double>(loose_steps) * loose_step +
                            static_cast<double>(r.steps + r.settle_steps - loose_steps) * settled_step;
            f.fall_time = fall;
            f.sample_grains = sample->grains, f.sample_settle_time = sample->settle_time;
            f.sample_seconds = sample->settle_seconds, f.pairs_per_grain = sample->pairs_per_grain_bed;
          }
        } catch (const dem::InstabilityError&) {
        }
      }
      r.forecast = f;
    }
  }
  return r;
}

}  // namespace drumroll
