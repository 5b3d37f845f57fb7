#include "run/check_report.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

namespace drumroll {

std::string duration_text(double seconds) {
  std::ostringstream o;
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) o << s / 3600 << " h " << (s % 3600) / 60 << " min";
  else if (s >= 60) o << s / 60 << " min " << s % 60 << " s";
  else o << std::max(seconds, 0.0) << " s";
  return o.str();
}

void print_check_report(std::ostream& out, const CheckReport& r) {
  out << "grains: " << r.grains << " (" << r.spheres << " spheres, " << r.superquadrics << " super-quadrics), "
      << r.fill_mass * 1e3 << " g\n";
  for (const std::string& note : r.notes) out << "note: " << note << "\n";
  if (r.motion == "prescribed")  // the free-rolling container has said this itself while it was built
    out << "container: " << r.container_mass << " kg, I = " << r.container_inertia << " kg m^2 about its axis (empty)\n";
  out << "run: " << r.t_end << " s = " << r.steps << " steps";
  if (r.settle_steps > 0) out << ", after settling for at most " << r.settle_time << " s = " << r.settle_steps << " steps";
  out << "; " << r.particle_steps << " particle-steps" << (r.settle_steps > 0 ? " at most" : "")
      << (r.may_end_early ? " (the run ends earlier if the container stops: stop.end_run)" : "") << "\n";
  if (r.unstable) {
    out << "unstable within the first " << r.unstable_within_steps << " steps: " << r.unstable_why << "\n";
  } else if (const auto& f = r.forecast) {
    out << "forecast: " << f->steps_per_second << " steps/s (" << f->particle_steps_per_second << " particle-steps/s) on "
        << f->threads << " threads in a " << f->steps << "-step burst of the scene as assembled";
    if (f->packed_steps_per_second > 0)
      out << ", " << f->packed_steps_per_second << " steps/s once settled (" << f->sample_grains
          << " of its grains settled in a box for " << f->sample_settle_time << " s in " << duration_text(f->sample_seconds)
          << ": " << f->pairs_per_grain << " pairs a grain within bounding reach, tiled and timed spinning in place; the loose bed lands in "
          << f->fall_time << " s)";
    out << " -> about " << duration_text(f->run_seconds);
    if (f->run_seconds >= 60) out << " (" << f->run_seconds << " s)";
    out << "\n";
  }
  out << r.file << ": " << (r.unstable ? "unstable" : "ok") << "\n";
}

}  // namespace drumroll
