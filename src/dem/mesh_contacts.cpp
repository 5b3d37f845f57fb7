#include "dem/mesh_contacts.hpp"

namespace drumroll::dem {

namespace {
bool has_face(const MeshHit* hits, int count, std::int32_t tri) {
  for (int q = 0; q < count; ++q)
    if (hits[q].touching && hits[q].region == TriangleRegion::Face && hits[q].feature == tri) return true;
  return false;
}
}  // namespace

void select_mesh_contacts(const TriangleMesh& mesh, const WallCandidate*, MeshHit* hits, int count,
                          const ContactHistory* history) {
  // Faces always count.
  for (int q = 0; q < count; ++q)
    hits[q].keep = hits[q].touching && hits[q].region == TriangleRegion::Face;
  // Edges: once per edge, and only if neither adjacent triangle has a face contact. Among
  // duplicates, the entry that already carries a spring wins.
  for (int q = 0; q < count; ++q) {
    MeshHit& h = hits[q];
    if (!h.touching || h.region != TriangleRegion::Edge) continue;
    const auto& tris = mesh.edge_tris[h.feature];
    if (has_face(hits, count, tris[0]) || (tris[1] >= 0 && has_face(hits, count, tris[1]))) continue;
    int owner = q;
    for (int p = 0; p < count; ++p)
      if (p != q && hits[p].touching && hits[p].region == TriangleRegion::Edge &&
          hits[p].feature == h.feature) {
        const bool p_hist = history[p].xi.squaredNorm() > 0, o_hist = history[owner].xi.squaredNorm() > 0;
        if ((p_hist && !o_hist) || (p_hist == o_hist && p < owner)) owner = p;
      }
    h.keep = (owner == q);
  }
  // Vertices: once per vertex, and only if no face or kept edge touching that vertex exists.
  for (int q = 0; q < count; ++q) {
    MeshHit& h = hits[q];
    if (!h.touching || h.region != TriangleRegion::Vertex) continue;
    const std::int32_t v = h.feature;
    bool covered = false;
    for (std::int32_t s = mesh.vertex_tri_start[v]; s < mesh.vertex_tri_start[v + 1] && !covered; ++s)
      covered = has_face(hits, count, mesh.vertex_tris[s]);
    for (std::int32_t s = mesh.vertex_edge_start[v]; s < mesh.vertex_edge_start[v + 1] && !covered; ++s)
      for (int p = 0; p < count && !covered; ++p)
        covered = hits[p].keep && hits[p].region == TriangleRegion::Edge &&
                  hits[p].feature == mesh.vertex_edges[s];
    if (covered) continue;
    int owner = q;
    for (int p = 0; p < count; ++p)
      if (p != q && hits[p].touching && hits[p].region == TriangleRegion::Vertex && hits[p].feature == v) {
        const bool p_hist = history[p].xi.squaredNorm() > 0, o_hist = history[owner].xi.squaredNorm() > 0;
        if ((p_hist && !o_hist) || (p_hist == o_hist && p < owner)) owner = p;
      }
    h.keep = (owner == q);
  }
  // A closest point exactly on a shared edge or vertex may, by round-off, be reported as inside
  // both faces. Contacts at the same point with the same normal are one contact.
  for (int q = 0; q < count; ++q) {
    if (!hits[q].keep) continue;
    const double tol2 = 1e-18 + 1e-20 * hits[q].closest.squaredNorm();
    for (int p = 0; p < q; ++p)
      if (hits[p].keep && (hits[p].closest - hits[q].closest).squaredNorm() < tol2 &&
          hits[p].g.normal.dot(hits[q].g.normal) > 1.0 - 1e-9) {
        const bool q_hist = history[q].xi.squaredNorm() > 0, p_hist = history[p].xi.squaredNorm() > 0;
        if (q_hist && !p_hist) hits[p].keep = false;
        else { hits[q].keep = false; break; }
      }
  }
}

}  // namespace drumroll::dem
