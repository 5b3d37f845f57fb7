#pragma once
// A container kinematics trace, CSV with a header and columns t, vx, vy, omega (s, m/s, m/s,
// rad/s), any sampling, as the paper imposed its measured container motion. Velocities are
// interpolated linearly between samples; displacements and the rotation angle are the exact
// integrals of that piecewise-linear velocity, so the pose always agrees with the velocities.
#include <string>
#include <vector>

namespace drumroll::coupling {

struct KinematicsAt {
  double vx = 0, vy = 0, omega = 0;  // at t
  double dx = 0, dy = 0, dangle = 0;  // integrated from t = 0
};

class KinematicsTrace {
 public:
  // Throws InputError naming the file (and line) for missing columns, non-monotonic time, NaN,
  // a trace that does not start at t = 0, or one that ends before t_end.
  static KinematicsTrace load(const std::string& path, double t_end);
  KinematicsAt at(double t) const;
  double end_time() const { return t_.back(); }

 private:
  std::vector<double> t_, vx_, vy_, w_;
  std::vector<double> x_, y_, a_;  // integrals at the samples
};

}  // namespace drumroll::coupling
