#include "dem/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace drumroll::dem {

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                       const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, TriangleRegion::Vertex, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, TriangleRegion::Vertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, TriangleRegion::Edge, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, TriangleRegion::Vertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, TriangleRegion::Edge, 2};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriangleRegion::Edge, 1};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {a + ab * v + ac * w, TriangleRegion::Face, 0};
}

TriangleMesh TriangleMesh::from_triangles(const std::vector<std::array<Vec3, 3>>& soup,
                                          double weld_tolerance) {
  TriangleMesh m;
  // Weld by quantised coordinates; neighbouring buckets are checked so points straddling a
  // bucket boundary still merge.
  std::map<std::tuple<long long, long long, long long>, std::int32_t> buckets;
  const double q = weld_tolerance > 0 ? weld_tolerance : 1e-12;
  auto weld = [&](const Vec3& p) -> std::int32_t {
    const long long kx = std::llround(p.x() / q), ky = std::llround(p.y() / q),
                    kz = std::llround(p.z() / q);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = buckets.find({kx + dx, ky + dy, kz + dz});
          if (it != buckets.end() && (m.vertices[it->second] - p).norm() <= q) return it->second;
        }
    const std::int32_t id = static_cast<std::int32_t>(m.vertices.size());
    m.vertices.push_back(p);
    buckets[{kx, ky, kz}] = id;
    return id;
  };
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> edge_ids;
  for (const auto& t : soup) {
    std::array<std::int32_t, 3> v{weld(t[0]), weld(t[1]), weld(t[2])};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;  // degenerate after welding
    const Vec3 n = (m.vertices[v[1]] - m.vertices[v[0]]).cross(m.vertices[v[2]] - m.vertices[v[0]]);
    if (n.norm() == 0.0) continue;
    const std::int32_t tri = static_cast<std::int32_t>(m.tri_vertices.size());
    m.tri_vertices.push_back(v);
    m.tri_normals.push_back(n.normalized());
    std::array<std::int32_t, 3> e{};
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(v[k], v[(k + 1) % 3]);
      auto [it, fresh] = edge_ids.try_emplace({key.first, key.second},
                                              static_cast<std::int32_t>(m.edge_tris.size()));
      if (fresh) m.edge_tris.push_back({tri, -1});
      else if (m.edge_tris[it->second][1] < 0) m.edge_tris[it->second][1] = tri;
      e[k] = it->second;
    }
    m.tri_edges.push_back(e);
  }
  if (m.tri_vertices.empty()) throw std::runtime_error("mesh has no non-degenerate triangles");

  const std::size_t nv = m.vertices.size();
  m.vertex_tri_start.assign(nv + 1, 0);
  for (const auto& t : m.tri_vertices) for (int k = 0; k < 3; ++k) ++m.vertex_tri_start[t[k] + 1];
  for (std::size_t i = 0; i < nv; ++i) m.vertex_tri_start[i + 1] += m.vertex_tri_start[i];
  m.vertex_tris.resize(m.vertex_tri_start[nv]);
  std::vector<std::int32_t> fill(m.vertex_tri_start.begin(), m.vertex_tri_start.end() - 1);
  for (std::size_t t = 0; t < m.tri_vertices.size(); ++t)
    for (int k = 0; k < 3; ++k) m.vertex_tris[fill[m.tri_vertices[t][k]]++] = static_cast<std::int32_t>(t);

  m.vertex_edge_start.assign(nv + 1, 0);
  std::vector<std::pair<std::int32_t, std::int32_t>> edge_vertices(m.edge_tris.size());
  for (const auto& [key, id] : edge_ids) edge_vertices[id] = key;
  for (const auto& [a, b] : edge_vertices) ++m.vertex_edge_start[a + 1], ++m.vertex_edge_start[b + 1];
  for (std::size_t i = 0; i < nv; ++i) m.vertex_edge_start[i + 1] += m.vertex_edge_start[i];
  m.vertex_edges.resize(m.vertex_edge_start[nv]);
  fill.assign(m.vertex_edge_start.begin(), m.vertex_edge_start.end() - 1);
  for (std::size_t e = 0; e < edge_vertices.size(); ++e) {
    m.vertex_edges[fill[edge_vertices[e].first]++] = static_cast<std::int32_t>(e);
    m.vertex_edges[fill[edge_vertices[e].second]++] = static_cast<std::int32_t>(e);
  }
  for (const Vec3& p : m.vertices) m.max_radius_ = std::max(m.max_radius_, p.norm());
  m.closed_ = std::all_of(m.edge_tris.begin(), m.edge_tris.end(), [](const auto& e) { return e[1] >= 0; });
  m.build_grid(0.0);
  return m;
}

bool TriangleMesh::inside(const Vec3& p) const {
  // Count crossings of a ray in a direction unlikely to graze edges or vertices
  // (Moeller & Trumbore 1997 ray-triangle test).
  const Vec3 d = Vec3(0.5773, 0.6547, 0.4880).normalized();
  int crossings = 0;
  for (std::size_t t = 0; t < tri_vertices.size(); ++t) {
    const Vec3 a = vertex(static_cast<int>(t), 0), e1 = vertex(static_cast<int>(t), 1) - a,
               e2 = vertex(static_cast<int>(t), 2) - a;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

void TriangleMesh::build_grid(double typical_cutoff) {
  Vec3 lo = vertices[0], hi = vertices[0];
  for (const Vec3& p : vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double mean_edge = 0;
  for (std::size_t t = 0; t < tri_vertices.size(); ++t)
    mean_edge += (vertex(static_cast<int>(t), 1) - vertex(static_cast<int>(t), 0)).norm();
  mean_edge /= static_cast<double>(tri_vertices.size());
  // Cells of a few cutoffs: a grain then meets only the triangles near it (a drum's long side
  // triangles in cells of their own length put ~40 in every query). An eighth of the mean
  // edge bounds how many cells one large triangle is listed in.
  grid_h_ = std::max({0.125 * mean_edge, 2.0 * typical_cutoff, 1e-9});
  const Vec3 extent = hi - lo;
  while ((extent / grid_h_).prod() > 4e6) grid_h_ *= 1.26;
  grid_lo_ = lo;
  for (int k = 0; k < 3; ++k) grid_dims_[k] = static_cast<int>(std::floor(extent[k] / grid_h_)) + 1;
  const std::size_t ncell = static_cast<std::size_t>(grid_dims_.prod());
  std::vector<std::vector<std::int32_t>> cells(ncell);
  auto clampc = [&](double v, int k) {
    return std::clamp(static_cast<int>(std::floor((v - grid_lo_[k]) / grid_h_)), 0, grid_dims_[k] - 1);
  };
  for (std::size_t t = 0; t < tri_vertices.size(); ++t) {
    Vec3 tlo = vertex(static_cast<int>(t), 0), thi = tlo;
    for (int k = 1; k < 3; ++k) tlo = tlo.cwiseMin(vertex(static_cast<int>(t), k)), thi = thi.cwiseMax(vertex(static_cast<int>(t), k));
    for (int z = clampc(tlo.z(), 2); z <= clampc(thi.z(), 2); ++z)
      for (int y = clampc(tlo.y(), 1); y <= clampc(thi.y(), 1); ++y)
        for (int x = clampc(tlo.x(), 0); x <= clampc(thi.x(), 0); ++x)
          cells[(static_cast<std::size_t>(z) * grid_dims_.y() + y) * grid_dims_.x() + x].push_back(static_cast<std::int32_t>(t));
  }
  grid_start_.assign(ncell + 1, 0);
  for (std::size_t c = 0; c < ncell; ++c) grid_start_[c + 1] = grid_start_[c] + static_cast<std::int32_t>(cells[c].size());
  grid_tris_.clear();
  grid_tris_.reserve(grid_start_[ncell]);
  for (const auto& c : cells) grid_tris_.insert(grid_tris_.end(), c.begin(), c.end());
}

void TriangleMesh::query(const Vec3& p, double cutoff, std::vector<std::int32_t>& out) const {
  out.clear();
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = static_cast<int>(std::floor((p[k] - cutoff - grid_lo_[k]) / grid_h_));
    hi[k] = static_cast<int>(std::floor((p[k] + cutoff - grid_lo_[k]) / grid_h_));
    if (hi[k] < 0 || lo[k] >= grid_dims_[k]) return;
    lo[k] = std::max(lo[k], 0), hi[k] = std::min(hi[k], grid_dims_[k] - 1);
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * grid_dims_.y() + y) * grid_dims_.x() + x;
        for (std::int32_t s = grid_start_[c]; s < grid_start_[c + 1]; ++s) out.push_back(grid_tris_[s]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace drumroll::dem
