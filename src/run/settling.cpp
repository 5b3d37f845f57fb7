#include "run/settling.hpp"

#include <omp.h>

#include <cmath>
#include <ostream>

#include "io/settled_bed.hpp"

namespace drumroll {

double rms_speed(const dem::Particles& p) {
  if (p.empty()) return 0;
  double s = 0;
  for (const Vec3& v : p.state.v) s += v.squaredNorm();
  return std::sqrt(s / static_cast<double>(p.size()));
}

void settle_bed(const Scenario& s, Scene& scene, std::ostream& log, const std::function<bool()>& interrupted) {
  if (!scene.needs_settling) return;
  dem::World& world = *scene.world;
  SettlingInfo info;
  const double t0 = omp_get_wtime();
  const std::int64_t check = std::max<std::int64_t>(1, static_cast<std::int64_t>(2e-3 / scene.dt));
  const double min_time = std::min(s.population.settle_time, 0.05);
  double last_report = t0;
  std::int64_t last_steps = 0;
  while (world.time() < s.population.settle_time) {
    world.steps(check);
    if (interrupted && interrupted()) throw SettlingInterrupted(world.time());
    info.rms_speed = rms_speed(world.particles());
    if (world.time() >= min_time && info.rms_speed < s.population.settle_speed) break;
    // Settling a paper-sized bed takes half an hour: say how it goes. It ends at settle_time at
    // the latest, so the ETA is an upper bound.
    if (const double now = omp_get_wtime(); now - last_report >= s.output.progress_every) {
      const double rate = static_cast<double>(world.steps() - last_steps) / (now - last_report);
      const double eta = (now - t0) * (s.population.settle_time - world.time()) / world.time();
      log << "  settling: t = " << world.time() << " / " << s.population.settle_time << " s, rms grain speed "
          << info.rms_speed << " m/s (done below " << s.population.settle_speed << "), "
          << rate * static_cast<double>(world.particles().size()) << " particle-steps/s, ETA at most "
          << static_cast<int>(eta / 60) << " min " << static_cast<int>(eta) % 60 << " s\n";
      last_report = now, last_steps = world.steps();
    }
  }
  info.time = world.time();
  info.steps = world.steps();
  info.wall_time = omp_get_wtime() - t0;
  log << "settled for " << info.time << " s (" << info.steps << " steps, " << info.wall_time
      << " s wall), rms grain speed " << info.rms_speed << " m/s\n";
  scene.settling = info;
  if (!s.population.save_settled.empty()) {
    const dem::WallPose frame = scene.container_wall >= 0 ? world.walls()[scene.container_wall].pose : dem::WallPose{};
    io::write_settled_bed(s.population.save_settled, world.particles(), frame);
    log << "settled bed saved to " << s.population.save_settled << "\n";
  }
  world.restart_clock_and_ledger();
  scene.needs_settling = false;
}

}  // namespace drumroll
