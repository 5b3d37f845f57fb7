#pragma once
// Walls: rigid surfaces with a pose and a twist. Geometry is stored in the wall's own frame, so a
// moving wall (a rotating drum, a rolling container) is moved by updating one pose, never its
// triangles. Each wall sums the loads its contacts put on it during a step.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dem/math.hpp"
#include "dem/triangle_mesh.hpp"

namespace drumroll::dem {

enum class WallKind { Plane, Cylinder, Mesh };

struct WallPose {
  Vec3 origin = Vec3::Zero();
  Quat orientation = Quat::Identity();  // wall frame -> world
};

struct WallTwist {
  Vec3 velocity = Vec3::Zero();          // of the wall-frame origin [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // about the origin, world frame [rad/s]
};

// Infinite plane through the wall origin; particles live on the side the normal points to.
struct PlaneGeometry {
  Vec3 normal = Vec3::UnitZ();  // wall frame, unit
};

// Inside surface of a cylinder: axis = wall-frame z, centred on the origin, |z| <= length/2.
struct CylinderGeometry {
  double radius = 0.0;
  double length = 0.0;
  bool capped = true;
};

enum CylinderFeature : int { kCylinderSide = 0, kCylinderCapLow = 1, kCylinderCapHigh = 2 };

class Wall {
 public:
  std::string name;
  WallKind kind = WallKind::Plane;
  PlaneGeometry plane;
  CylinderGeometry cylinder;
  std::shared_ptr<const TriangleMesh> mesh;

  WallPose pose;
  WallTwist twist;
  // A wall moved by someone else (the coupling, a prescribed trace) keeps its pose between steps;
  // otherwise the world advances it with its constant twist.
  bool externally_driven = false;

  // Loads of the last step: total force on the wall and torque about torque_reference.
  Vec3 torque_reference = Vec3::Zero();
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();

  Vec3 to_local(const Vec3& p) const { return pose.orientation.conjugate() * (p - pose.origin); }
  Vec3 to_world(const Vec3& p) const { return pose.origin + pose.orientation * p; }
  Vec3 direction_to_world(const Vec3& d) const { return pose.orientation * d; }
  Vec3 velocity_at(const Vec3& p) const {
    return twist.velocity + twist.angular_velocity.cross(p - pose.origin);
  }

  // Advances the pose over dt with the (constant) twist: exact for constant twist.
  void advance(double dt);

  // The quantity whose change bounds how much a particle's gap to this wall may have changed:
  // signed distance for a plane, (rho, z) for a cylinder, the local position for a mesh.
  // A cylinder spinning about its own axis leaves (rho, z), hence its contact lists, unchanged.
  Vec3 gap_key(const Vec3& world_point) const;

  // Upper bound on how fast any point of the surface near the grains moves, ignoring motions
  // that leave the surface in place (a cylinder spinning about its axis, a plane sliding in
  // itself). `reach` bounds the distance of the grains from the wall origin. [m/s]
  double surface_speed_bound(double reach) const;
};

// A wall's pose prepared for evaluating gap keys of many points (no quaternion per point).
struct GapKeyFrame {
  WallKind kind;
  Vec3 origin;
  Vec3 direction;  // plane normal or cylinder axis, world frame
  Mat3 to_local;   // world -> wall frame rotation
  explicit GapKeyFrame(const Wall& w);
  Vec3 operator()(const Vec3& p) const {
    const Vec3 d = p - origin;
    switch (kind) {
      case WallKind::Plane: return Vec3(d.dot(direction), 0, 0);
      case WallKind::Cylinder: {
        const double z = d.dot(direction);
        return Vec3(std::sqrt(std::max(d.squaredNorm() - z * z, 0.0)), z, 0);
      }
      case WallKind::Mesh: break;
    }
    return to_local * d;
  }
};

// Signed clearance of a point from a wall: distance to the surface, negative on the wrong side
// (behind a plane, outside a cylinder or a closed mesh). For a mesh the distance is searched only
// up to `cap` (returned when nothing is closer).
double wall_clearance(const Wall& w, const Vec3& world_point, double cap = HUGE_VAL);

Wall make_plane_wall(const Vec3& point, const Vec3& normal);
Wall make_cylinder_wall(const Vec3& axis_origin, const Vec3& axis_direction, double radius,
                        double length, bool capped);
Wall make_mesh_wall(std::shared_ptr<const TriangleMesh> mesh);

// Rotation taking the z axis onto the unit vector d.
Quat rotation_from_z(const Vec3& d);

}  // namespace drumroll::dem
