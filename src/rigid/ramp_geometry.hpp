#pragma once
// Geometry of the ramp-release scene, in the plane of motion. World frame: x horizontal in the
// direction of travel, y up, z along the container's axis. The ramp's foot is at the origin; the
// ramp rises towards -x at angle theta for `ramp_length` along the incline; the floor is y = 0
// for 0 <= x <= floor_length.
#include "dem/math.hpp"

namespace drumroll::rigid {

struct RampGeometry {
  double angle = 0.5;          // [rad]
  double ramp_length = 0.4;    // along the incline [m]
  double floor_length = 1.0;   // [m]

  Vec3 down_slope() const { return Vec3(std::cos(angle), -std::sin(angle), 0); }
  Vec3 ramp_normal() const { return Vec3(std::sin(angle), std::cos(angle), 0); }
  // Point of the ramp surface at distance s up the incline from the foot.
  Vec3 ramp_point(double s) const { return -s * down_slope(); }
  // Axis of a cylinder of radius R touching the ramp at distance s from the foot.
  Vec3 axis_on_ramp(double s, double R) const { return ramp_point(s) + R * ramp_normal(); }
  // Closest approach to the foot: beyond it (nearer the foot) the cylinder touches the floor too.
  double min_start_distance(double R) const { return R * std::tan(0.5 * angle); }
};

}  // namespace drumroll::rigid
