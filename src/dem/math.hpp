#pragma once
// Small vector and rotation helpers shared by the DEM core. Eigen supplies the types.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace drumroll {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // unit quaternion: body frame -> world frame

inline constexpr double kPi = 3.14159265358979323846;

// Rotation by the vector angle `theta` (axis * angle) as a unit quaternion; exact for any angle.
inline Quat quat_from_rotation_vector(const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return Quat::Identity();
  const double h = 0.5 * angle;
  const Vec3 axis = theta / angle;
  const double s = std::sin(h);
  return Quat(std::cos(h), s * axis.x(), s * axis.y(), s * axis.z());
}

// Advances an orientation by a world-frame angular velocity held constant over dt.
inline Quat rotate_world(const Quat& q, const Vec3& omega, double dt) {
  return (quat_from_rotation_vector(omega * dt) * q).normalized();
}

inline double square(double x) { return x * x; }

}  // namespace drumroll
