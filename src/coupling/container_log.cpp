#include "coupling/container_log.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace drumroll::coupling {

ContainerLog::ContainerLog(io::AppendableTable* table, const StopDef& stop, double dt)
    : table_(table), stop_(stop), dt_(dt) {}

void ContainerLog::record(double t, const ContainerSample& c) {
  last_ = c;
  last_t_ = t;
  if (table_) table_->append({t, c.x, c.y, c.angle, c.vx, c.vy, c.omega});
  if (t >= next_csv_ - 0.5 * dt_) {
    csv_.push_back({t, c.vx, c.vy, c.omega});
    next_csv_ += kCsvInterval;
  }
  const double speed = std::hypot(c.vx, c.vy);
  max_speed_ = std::max(max_speed_, speed);
  if (!foot_time_ && c.x >= 0.0) foot_time_ = t;
  // Stopped: speed and spin stay below their thresholds for the hold time, after having moved.
  if (!stop_time_ && max_speed_ > stop_.speed) {
    if (speed < stop_.speed && std::abs(c.omega) < stop_.spin) {
      if (!below_since_) below_since_ = t;
      if (t - *below_since_ >= stop_.hold) {
        stop_time_ = *below_since_;
        stop_x_ = c.x;
      }
    } else {
      below_since_.reset();
    }
  }
}

void ContainerLog::write_kinematics_csv(const std::string& path) const {
  std::ofstream o(path);
  o << "t,vx,vy,omega\n";
  char line[160];
  auto rows = csv_;
  // The trace always reaches the end of the run, so it can replay all of it.
  if (rows.empty() || last_t_ > rows.back()[0] + 1e-9) rows.push_back({last_t_, last_.vx, last_.vy, last_.omega});
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%.9f,%.9g,%.9g,%.9g\n", r[0], r[1], r[2], r[3]);
    o << line;
  }
}

}  // namespace drumroll::coupling
