#include "run/check.hpp"

#include <omp.h>

#include <cmath>
#include <ostream>
#include <sstream>

#include "run/run_scene.hpp"

namespace drumroll {

namespace {

std::string duration_text(double seconds) {
  std::ostringstream o;
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) o << s / 3600 << " h " << (s % 3600) / 60 << " min";
  else if (s >= 60) o << s / 60 << " min " << s % 60 << " s";
  else o << std::max(seconds, 0.0) << " s";
  return o.str();
}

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

int check_scenario(const Scenario& s, const CheckOptions& options, std::ostream& out) {
  RunScene rs = prepare_scene(s, {nullptr, false, {}}, out);  // as `run` prepares it, but for settling
  dem::World& world = *rs.scene.world;
  const Scene& scene = rs.scene;
  const OutputSchedule& schedule = rs.schedule;
  coupling::ContainerMotion* motion = rs.motion.get();
  out << "grains: " << rs.fill.grains << " (" << rs.fill.spheres << " spheres, " << rs.fill.grains - rs.fill.spheres
      << " super-quadrics), " << rs.fill.mass * 1e3 << " g\n";
  const std::size_t grains = world.particles().size();  // a frozen fill has left the DEM world
  for (const std::string& note : schedule.notes) out << "note: " << note << "\n";
  if (motion && s.motion.mode == "prescribed")  // the free-rolling container has said this itself
    out << "container: " << motion->mass() << " kg, I = " << motion->inertia() << " kg m^2 about its axis (empty)\n";
  const std::int64_t settle_steps =
      scene.needs_settling ? static_cast<std::int64_t>(std::ceil(s.population.settle_time / world.dt())) : 0;
  const double particle_steps = static_cast<double>(grains) * static_cast<double>(schedule.total_steps + settle_steps);
  out << "run: " << s.simulation.t_end << " s = " << schedule.total_steps << " steps";
  if (settle_steps > 0) out << ", after settling for at most " << s.population.settle_time << " s = " << settle_steps << " steps";
  out << "; " << particle_steps << " particle-steps" << (settle_steps > 0 ? " at most" : "")
      << (motion && s.stop.end_run ? " (the run ends earlier if the container stops: stop.end_run)" : "") << "\n";

  int code = 0;
  if (options.burst_seconds > 0 && grains > 0) {
    const Burst b = timed_burst(world, motion, options.burst_seconds);
    if (b.unstable) {
      out << "unstable within the first " << b.steps + 2 << " steps: " << b.why << "\n";
      code = 3;
    } else {
      const double rate = static_cast<double>(b.steps) / b.seconds;
      out << "forecast: " << rate << " steps/s (" << rate * static_cast<double>(grains) << " particle-steps/s) on "
          << omp_get_max_threads() << " threads in a " << b.steps << "-step burst of the scene as assembled"
          << (scene.needs_settling ? ", before settling (a settled bed has more contacts: a lower bound)" : "")
          << " -> about " << duration_text(static_cast<double>(schedule.total_steps + settle_steps) / rate) << "\n";
    }
  }
  out << s.file << ": " << (code == 0 ? "ok" : "unstable") << "\n";
  return code;
}

}  // namespace drumroll
