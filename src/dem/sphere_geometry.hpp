#pragma once
// Contact geometry of spheres with spheres and with the analytic walls. The contact point is the
// middle of the overlap region, on the line of centres (or along the wall normal).
#include <cmath>

#include "dem/contact_geometry.hpp"
#include "dem/triangle_mesh.hpp"

namespace drumroll::dem {

// Sphere i (xi, ri) against sphere j; normal points from j to i.
inline bool sphere_sphere(const Vec3& xi, double ri, const Vec3& xj, double rj,
                          ContactGeometry& g) {
  const Vec3 d = xi - xj;
  const double sum = ri + rj;
  const double dist2 = d.squaredNorm();
  if (dist2 >= sum * sum || dist2 == 0.0) return false;
  const double dist = std::sqrt(dist2);
  g.normal = d / dist;
  g.overlap = sum - dist;
  g.point = xi - (ri - 0.5 * g.overlap) * g.normal;
  return true;
}

// Sphere against the plane through `origin` with unit normal n (world frame).
inline bool sphere_plane(const Vec3& x, double r, const Vec3& origin, const Vec3& n,
                         ContactGeometry& g) {
  const double d = (x - origin).dot(n);
  if (d >= r) return false;
  g.normal = n;
  g.overlap = r - d;
  g.point = x - (r - 0.5 * g.overlap) * n;
  return true;
}

// Sphere inside the side of a cylinder (axis through `origin` along unit `axis`).
inline bool sphere_cylinder_side(const Vec3& x, double r, const Vec3& origin, const Vec3& axis,
                                 double radius, double half_length, ContactGeometry& g) {
  const Vec3 p = x - origin;
  const double z = p.dot(axis);
  if (std::abs(z) > half_length) return false;
  const Vec3 radial = p - z * axis;
  const double rho2 = radial.squaredNorm();
  // Clear of the side by more than round-off: no square root (most candidates are clear, and the
  // branch below would wait on it).
  const double clear = radius - r;
  if (clear > 0 && rho2 < (1 - 1e-12) * clear * clear) return false;
  const double rho = std::sqrt(rho2);
  // The wall is the inside of a shell of no thickness: a grain whose centre is outside it (one
  // that left an open tube past its rim) does not touch it.
  if (rho + r <= radius || rho == 0.0 || rho >= radius) return false;
  const Vec3 out = radial / rho;
  g.normal = -out;
  g.overlap = rho + r - radius;
  g.point = x + (r - 0.5 * g.overlap) * out;
  return true;
}

// Sphere inside an end cap of a cylinder: side = -1 for the cap at z = -L/2, +1 for z = +L/2.
inline bool sphere_cylinder_cap(const Vec3& x, double r, const Vec3& origin, const Vec3& axis,
                                double radius, double half_length, int side,
                                ContactGeometry& g) {
  const Vec3 p = x - origin;
  const double z = p.dot(axis);
  const double gap = half_length - side * z;
  if (gap >= r || gap <= 0) return false;  // centre beyond the cap: outside the container
  if ((p - z * axis).squaredNorm() > radius * radius) return false;
  g.normal = -side * axis;
  g.overlap = r - gap;
  g.point = x - (r - 0.5 * g.overlap) * g.normal;
  return true;
}

// Sphere against one triangle (two-sided): the normal points from the closest point to the centre.
inline bool sphere_triangle(const Vec3& x, double r, const Vec3& a, const Vec3& b, const Vec3& c,
                            ContactGeometry& g, ClosestPoint& where) {
  where = closest_point_on_triangle(x, a, b, c);
  const Vec3 d = x - where.point;
  const double dist2 = d.squaredNorm();
  if (dist2 >= r * r) return false;
  const double dist = std::sqrt(dist2);
  if (dist > 1e-12 * r) {
    g.normal = d / dist;
  } else {
    g.normal = (b - a).cross(c - a).normalized();  // centre on the surface: use the face normal
  }
  g.overlap = r - dist;
  g.point = x - (r - 0.5 * g.overlap) * g.normal;
  return true;
}

}  // namespace drumroll::dem
