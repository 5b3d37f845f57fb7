#pragma once
// Contacts of one grain with one triangle-mesh wall. Every candidate triangle whose plane the
// grain's bounding sphere reaches reports its closest point and whether it lies on the face, an
// edge or a vertex. A contact on a shared edge or
// vertex is seen by several triangles but counted once, and not at all when a face contact of an
// adjacent triangle already covers it (cf. Su, Gu & Xu, Powder Technol. 208, 2011). A contact that
// moves from one triangle to its neighbour keeps its tangential spring: the history of an entry
// that stopped touching passes to the nearest new contact of the same grain.
#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/contact_lists.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/wall.hpp"

namespace drumroll::dem {

struct MeshHit {
  ContactGeometry g;          // wall frame
  Vec3 closest = Vec3::Zero();  // closest point on the triangle, wall frame
  TriangleRegion region = TriangleRegion::Face;
  std::int32_t feature = -1;  // triangle, edge or vertex id by region
  bool touching = false;
  bool keep = false;
};

// Marks which touching hits survive the shared-feature rules.
void select_mesh_contacts(const TriangleMesh& mesh, const WallCandidate* cand, MeshHit* hits,
                          int count, const ContactHistory* history);

// `touches(a, b, c, g, where)` tests the grain against one triangle in the wall frame; `centre`
// is the grain's centre in that frame and `r` its bounding radius (also the reach for handing
// springs over).
template <class Touches, class Apply, class Release>
void mesh_contacts(const Wall& w, const Vec3& centre, double r, const WallCandidate* cand, ContactHistory* history,
                   int count, Touches&& touches, Apply&& apply, Release&& release) {
  const TriangleMesh& mesh = *w.mesh;
  thread_local std::vector<MeshHit> hits;
  hits.assign(count, MeshHit{});
  for (int q = 0; q < count; ++q) {
    const std::int32_t t = cand[q].feature;
    // A triangle whose plane is beyond the bounding sphere cannot touch; with no history to hand
    // over, its closest point is not needed either. (The margin covers the rounding of the two
    // distances: the closest point is never nearer than the plane.)
    const bool clear = activity_of(history[q]) == PairActivity::Apart;
    if (clear && std::abs(mesh.tri_normals[t].dot(centre - mesh.vertex(t, 0))) > r * (1.0 + 1e-9)) continue;
    ClosestPoint cp;
    MeshHit& h = hits[q];
    h.touching = touches(mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2), h.g, cp);
    h.closest = cp.point;
    h.region = cp.region;
    h.feature = cp.region == TriangleRegion::Face   ? t
                : cp.region == TriangleRegion::Edge ? mesh.tri_edges[t][cp.local_index]
                                                    : mesh.tri_vertices[t][cp.local_index];
  }
  select_mesh_contacts(mesh, cand, hits.data(), count, history);

  // Hand springs of contacts that ended (or were merged away) to the nearest new contact.
  for (int q = 0; q < count; ++q) {
    if (hits[q].keep || history[q].xi.squaredNorm() == 0.0) continue;
    int best = -1;
    double best_d2 = 4.0 * r * r;
    for (int p = 0; p < count; ++p) {
      if (!hits[p].keep || history[p].xi.squaredNorm() != 0.0) continue;
      const double d2 = (hits[p].g.point - hits[q].closest).squaredNorm();
      if (d2 < best_d2) best = p, best_d2 = d2;
    }
    if (best >= 0) {
      history[best].xi = history[q].xi;
      history[best].damping = history[q].damping;
      history[q] = ContactHistory{};
    }
  }
  for (int q = 0; q < count; ++q) {
    if (hits[q].keep) {
      ContactGeometry g = hits[q].g;
      g.normal = w.direction_to_world(g.normal);
      g.point = w.to_world(g.point);
      apply(g, history[q]);
    } else if (history[q].xi.squaredNorm() > 0.0 || history[q].overlap > 0.0) {
      release(history[q]);
    }
  }
}

}  // namespace drumroll::dem
