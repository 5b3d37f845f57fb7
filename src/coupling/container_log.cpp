#include "coupling/container_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/durable_file.hpp"

namespace drumroll::coupling {

ContainerLog::ContainerLog(io::AppendableTable* table, const StopDef& stop, double dt, std::optional<double> flat_x)
    : table_(table), stop_(stop), dt_(dt), flat_x_(flat_x) {}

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
  // The axis over the foot of the ramp (x = 0): the rim meets the floor R tan(theta / 2) later.
  if (!foot_time_ && c.x >= 0.0) foot_time_ = t;
  if (!flat_time_ && flat_x_ && c.x >= *flat_x_) flat_time_ = t;
  // Only a container that has moved can stop (it is released at rest).
  if (stop_time_ || max_speed_ <= stop_.speed) return;
  watch_speed(t, speed, c);
  if (!stop_time_ && stop_.amplitude > 0) watch_rocking(t, c.x);
}

// Stopped: speed and spin stay below their thresholds for the hold time.
void ContainerLog::watch_speed(double t, double speed, const ContainerSample& c) {
  if (speed < stop_.speed && std::abs(c.omega) < stop_.spin) {
    if (!below_since_) below_since_ = t, x_below_since_ = c.x;
    if (t - *below_since_ >= stop_.hold) {
      // Time and place of the same instant: the container may still creep during the hold.
      stop_time_ = *below_since_;
      stop_x_ = x_below_since_;
    }
  } else {
    below_since_.reset();
  }
}

// Stopped rocking: over the last window the position has stayed within a band of 2 amplitude;
// the stop is the window's start, the distance the band's centre.
void ContainerLog::watch_rocking(double t, double x) {
  if (t < next_rocking_ - 0.5 * dt_) return;
  next_rocking_ = t + kRockingInterval;
  recent_x_.push_back({t, x});
  while (recent_x_.size() > 1 && recent_x_[1][0] <= t - stop_.window + 0.5 * dt_) recent_x_.pop_front();
  if (recent_x_.front()[0] > t - stop_.window + 0.5 * dt_) return;  // not a full window yet
  const auto [lo, hi] = std::minmax_element(recent_x_.begin(), recent_x_.end(),
                                            [](const auto& a, const auto& b) { return a[1] < b[1]; });
  const double swing = (*hi)[1] - (*lo)[1];
  if (swing > 2.0 * stop_.amplitude) return;
  stop_time_ = recent_x_.front()[0];
  stop_x_ = 0.5 * ((*hi)[1] + (*lo)[1]);
  rocking_amplitude_ = 0.5 * swing;
}

void ContainerLog::write_kinematics_csv(const std::string& path) const {
  std::string o = "t,vx,vy,omega\n";
  char line[160];
  auto rows = csv_;
  // The trace always reaches the end of the run, so it can replay all of it.
  if (rows.empty() || last_t_ > rows.back()[0] + 1e-9) rows.push_back({last_t_, last_.vx, last_.vy, last_.omega});
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%.9f,%.9g,%.9g,%.9g\n", r[0], r[1], r[2], r[3]);
    o += line;
  }
  io::write_file_atomically(path, o);
}

namespace {
std::vector<double> sample_values(const ContainerSample& c) {
  return {c.x, c.y, c.angle, c.vx, c.vy, c.omega, c.kinetic, c.potential, c.dissipated_rigid, c.work_on_container, c.work_by_driver};
}
ContainerSample sample_from(const std::vector<double>& v) {
  if (v.size() != 11) throw restart::CheckpointError("checkpoint entry 'log.last' has the wrong length");
  ContainerSample c;
  c.x = v[0], c.y = v[1], c.angle = v[2], c.vx = v[3], c.vy = v[4], c.omega = v[5];
  c.kinetic = v[6], c.potential = v[7], c.dissipated_rigid = v[8], c.work_on_container = v[9], c.work_by_driver = v[10];
  return c;
}
}  // namespace

void ContainerLog::save_state(restart::StateArchive& a) const {
  std::vector<double> rows;
  for (const auto& r : csv_) rows.insert(rows.end(), r.begin(), r.end());
  a.put("log.csv", rows);
  a.put("log.next_csv", next_csv_);
  a.put("log.below_since", below_since_), a.put("log.stop_time", stop_time_);
  a.put("log.x_below_since", x_below_since_);
  a.put("log.stop_x", stop_x_), a.put("log.foot_time", foot_time_), a.put("log.flat_time", flat_time_);
  a.put("log.last", sample_values(last_));
  a.put("log.last_t", last_t_);
  a.put("log.max_speed", max_speed_);
  std::vector<double> ts, xs;
  for (const auto& r : recent_x_) ts.push_back(r[0]), xs.push_back(r[1]);
  a.put("log.recent_t", ts), a.put("log.recent_x", xs);
  a.put("log.next_rocking", next_rocking_), a.put("log.rocking_amplitude", rocking_amplitude_);
}

void ContainerLog::restore_state(const restart::StateArchive& a) {
  const auto& rows = a.real_array("log.csv");
  csv_.clear();
  for (std::size_t k = 0; k + 3 < rows.size(); k += 4) csv_.push_back({rows[k], rows[k + 1], rows[k + 2], rows[k + 3]});
  next_csv_ = a.real("log.next_csv");
  below_since_ = a.optional_real("log.below_since"), stop_time_ = a.optional_real("log.stop_time");
  stop_x_ = a.optional_real("log.stop_x"), foot_time_ = a.optional_real("log.foot_time");
  flat_time_ = a.optional_real("log.flat_time");
  last_ = sample_from(a.real_array("log.last"));
  // Checkpoints from before the stop place was kept lack it: a hold under way then takes the
  // position at the checkpoint (within the hold's creep, speed x hold, of the right one).
  x_below_since_ = a.reals.count("log.x_below_since") ? a.real("log.x_below_since") : last_.x;
  last_t_ = a.real("log.last_t");
  max_speed_ = a.real("log.max_speed");
  recent_x_.clear();
  // Checkpoints written before the rocking criterion existed lack its state: it starts empty.
  if (!a.reals.count("log.recent_t")) return;
  const auto &ts = a.real_array("log.recent_t"), &xs = a.real_array("log.recent_x");
  if (ts.size() != xs.size()) throw restart::CheckpointError("checkpoint entries 'log.recent_t/x' differ in length");
  for (std::size_t k = 0; k < ts.size(); ++k) recent_x_.push_back({ts[k], xs[k]});
  next_rocking_ = a.real("log.next_rocking");
  rocking_amplitude_ = a.optional_real("log.rocking_amplitude");
}

}  // namespace drumroll::coupling
