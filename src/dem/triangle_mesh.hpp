#pragma once
// Triangle mesh wall geometry with topology (shared vertices and edges), so that a grain touching
// a shared edge or vertex is counted once, and a uniform grid over the triangles for O(1) queries.
// Meshes are two-sided: the contact normal points from the closest surface point to the grain.
#include <array>
#include <cstdint>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

enum class TriangleRegion : std::uint8_t { Face, Edge, Vertex };

struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  TriangleRegion region = TriangleRegion::Face;
  int local_index = 0;  // edge k = (v_k, v_{k+1}) or vertex k of the triangle
};

// Closest point on triangle (a, b, c) to p, with the Voronoi region it lies in
// (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5).
ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleMesh {
 public:
  // Builds topology from a triangle soup; vertices closer than weld_tolerance are merged.
  static TriangleMesh from_triangles(const std::vector<std::array<Vec3, 3>>& soup,
                                     double weld_tolerance);

  std::size_t triangles() const { return tri_vertices.size(); }
  const Vec3& vertex(int tri, int k) const { return vertices[tri_vertices[tri][k]]; }
  double max_vertex_distance() const { return max_radius_; }

  // Closed: every edge is shared by two triangles. Then inside() is meaningful.
  bool closed() const { return closed_; }
  // Point-in-mesh by ray parity (closed meshes; wall frame).
  bool inside(const Vec3& p) const;

  // Triangles whose distance to p may be below `cutoff` (a superset; exact test by the caller).
  void query(const Vec3& p, double cutoff, std::vector<std::int32_t>& out) const;
  // Prepares the query grid for cutoffs up to about `typical_cutoff`.
  void build_grid(double typical_cutoff);

  std::vector<Vec3> vertices;
  std::vector<std::array<std::int32_t, 3>> tri_vertices;
  std::vector<std::array<std::int32_t, 3>> tri_edges;  // edge k joins vertex k and k+1
  std::vector<Vec3> tri_normals;
  std::vector<std::array<std::int32_t, 2>> edge_tris;  // -1 when the edge is a border
  std::vector<std::int32_t> vertex_tri_start, vertex_tris;    // CSR: triangles at each vertex
  std::vector<std::int32_t> vertex_edge_start, vertex_edges;  // CSR: edges at each vertex

 private:
  Vec3 grid_lo_ = Vec3::Zero();
  double grid_h_ = 1.0;
  Eigen::Vector3i grid_dims_ = Eigen::Vector3i::Ones();
  std::vector<std::int32_t> grid_start_, grid_tris_;
  double max_radius_ = 0.0;
  bool closed_ = false;
};

}  // namespace drumroll::dem
