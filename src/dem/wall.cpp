#include "dem/wall.hpp"

#include <algorithm>
#include <cmath>

namespace drumroll::dem {

void Wall::advance(double dt) {
  pose.origin += twist.velocity * dt;
  pose.orientation = rotate_world(pose.orientation, twist.angular_velocity, dt);
}

double Wall::surface_speed_bound(double reach) const {
  const Vec3& V = twist.velocity;
  const Vec3& W = twist.angular_velocity;
  switch (kind) {
    case WallKind::Plane: {
      const Vec3 n = direction_to_world(plane.normal);
      return std::abs(V.dot(n)) + (W - W.dot(n) * n).norm() * reach;
    }
    case WallKind::Cylinder: {
      const Vec3 a = direction_to_world(Vec3::UnitZ());
      const double extent = std::hypot(cylinder.radius, 0.5 * cylinder.length);
      return V.norm() + (W - W.dot(a) * a).norm() * extent;
    }
    case WallKind::Mesh: break;
  }
  return V.norm() + W.norm() * mesh->max_vertex_distance();
}

Vec3 Wall::gap_key(const Vec3& p) const { return GapKeyFrame(*this)(p); }

GapKeyFrame::GapKeyFrame(const Wall& w)
    : kind(w.kind), origin(w.pose.origin),
      direction(w.kind == WallKind::Plane ? w.direction_to_world(w.plane.normal) : w.direction_to_world(Vec3::UnitZ())),
      to_local(w.pose.orientation.conjugate().toRotationMatrix()) {}

double wall_clearance(const Wall& w, const Vec3& p, double cap) {
  const Vec3 l = w.to_local(p);
  switch (w.kind) {
    case WallKind::Plane: return l.dot(w.plane.normal);
    case WallKind::Cylinder: {
      const double side = w.cylinder.radius - std::hypot(l.x(), l.y());
      const double ends = 0.5 * w.cylinder.length - std::abs(l.z());
      return std::min(side, ends);
    }
    case WallKind::Mesh: break;
  }
  double best = cap;
  std::vector<std::int32_t> tris;
  w.mesh->query(l, std::min(cap, w.mesh->max_vertex_distance() + l.norm()), tris);
  for (std::int32_t t : tris) {
    const ClosestPoint cp = closest_point_on_triangle(l, w.mesh->vertex(t, 0), w.mesh->vertex(t, 1), w.mesh->vertex(t, 2));
    best = std::min(best, (cp.point - l).norm());
  }
  if (w.mesh->closed() && !w.mesh->inside(l)) return -best;  // outside a closed mesh
  return best;
}

Quat rotation_from_z(const Vec3& d) {
  return Quat::FromTwoVectors(Vec3::UnitZ(), d.normalized());
}

Wall make_plane_wall(const Vec3& point, const Vec3& normal) {
  Wall w;
  w.kind = WallKind::Plane;
  w.pose.origin = point;
  w.plane.normal = normal.normalized();
  w.torque_reference = point;
  return w;
}

Wall make_cylinder_wall(const Vec3& axis_origin, const Vec3& axis_direction, double radius,
                        double length, bool capped) {
  Wall w;
  w.kind = WallKind::Cylinder;
  w.pose.origin = axis_origin;
  w.pose.orientation = rotation_from_z(axis_direction);
  w.cylinder = {radius, length, capped};
  w.torque_reference = axis_origin;
  return w;
}

Wall make_mesh_wall(std::shared_ptr<const TriangleMesh> mesh) {
  Wall w;
  w.kind = WallKind::Mesh;
  w.mesh = std::move(mesh);
  return w;
}

}  // namespace drumroll::dem
