// Particle-wall contacts: candidate lists (rebuilt with the neighbour list) and one grain's wall
// contacts. The contact pass (contact_pass.cpp) evaluates these for each range of grains right
// after the range's pairs, while the range's grains are still in cache (the grains touching a
// wall are scattered through the grain order), and sums the walls' loads per range in a fixed
// order, so they are independent of the thread count.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/contact_force.hpp"
#include "dem/integrator.hpp"
#include "dem/mesh_contacts.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/world.hpp"

namespace drumroll::dem {

namespace {

// Features of wall w that a grain of bounding radius r at x may touch within `cutoff` of its
// surface.
void wall_candidates(const Wall& w, const Vec3& x, double r, double cutoff,
                     std::vector<std::int32_t>& tri_scratch, std::vector<WallCandidate>& out,
                     std::int32_t wall_index) {
  const double reach = r + cutoff;
  const Vec3 l = w.to_local(x);
  switch (w.kind) {
    case WallKind::Plane:
      if (l.dot(w.plane.normal) < reach) out.push_back({wall_index, 0});
      break;
    case WallKind::Cylinder: {
      const double rho = std::hypot(l.x(), l.y());
      const double hl = 0.5 * w.cylinder.length;
      if (std::abs(l.z()) <= hl + reach && rho + reach > w.cylinder.radius)
        out.push_back({wall_index, kCylinderSide});
      if (w.cylinder.capped && rho <= w.cylinder.radius + reach) {
        if (l.z() - reach < -hl) out.push_back({wall_index, kCylinderCapLow});
        if (l.z() + reach > hl) out.push_back({wall_index, kCylinderCapHigh});
      }
      break;
    }
    case WallKind::Mesh: {
      w.mesh->query(l, reach, tri_scratch);
      for (std::int32_t t : tri_scratch) {
        const ClosestPoint cp = closest_point_on_triangle(l, w.mesh->vertex(t, 0), w.mesh->vertex(t, 1),
                                                          w.mesh->vertex(t, 2));
        if ((cp.point - l).squaredNorm() < reach * reach) out.push_back({wall_index, t});
      }
      break;
    }
  }
}
}  // namespace

void World::build_wall_candidates(const std::vector<std::int32_t>& old_of_new) {
  const std::size_t n = particles_.size();
  const auto& x = particles_.state.x;
  const auto& r = particles_.props.bound_radius;
  // The list before this rebuild moves to previous_wall_list_, whose arrays are refilled in
  // place: no allocation (and no zero-filled pages) unless the list grows.
  std::swap(wall_list_, previous_wall_list_);
  const WallContactList& old = previous_wall_list_;
  wall_list_.start.assign(n + 1, 0);
  wall_list_.key_at_build.resize(walls_.size());
  for (auto& key : wall_list_.key_at_build) key.resize(n);  // every entry written below

  std::vector<std::vector<WallCandidate>>& local = wall_finds_;
  std::vector<std::size_t> block;
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      local.resize(nt);
      for (auto& l : local) l.clear();
      block.resize(nt + 1);
      for (int k = 0; k <= nt; ++k) block[k] = n * k / nt;
    }
    std::vector<std::int32_t> tris;
    for (std::size_t i = block[t]; i < block[t + 1]; ++i) {
      const std::size_t first = local[t].size();
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        wall_list_.key_at_build[w][i] = walls_[w].gap_key(x[i]);
        wall_candidates(walls_[w], x[i], r[i], settings_.skin, tris, local[t], static_cast<std::int32_t>(w));
      }
      wall_list_.start[i + 1] = static_cast<std::int32_t>(local[t].size() - first);
    }
  }
  for (std::size_t i = 0; i < n; ++i) wall_list_.start[i + 1] += wall_list_.start[i];
  wall_list_.candidate.resize(wall_list_.start[n]);
  for (std::size_t t = 0; t < local.size(); ++t)
    std::copy(local[t].begin(), local[t].end(), wall_list_.candidate.begin() + wall_list_.start[block[t]]);
  wall_list_.history.assign(wall_list_.candidate.size(), ContactHistory{});
  wall_list_.support_warm.assign(wall_list_.candidate.size(), CylinderSideWarmStart{});

  if (old.history.empty()) return;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t o = old_of_new[i];
    for (std::int32_t k = wall_list_.start[i]; k < wall_list_.start[i + 1]; ++k) {
      const WallCandidate& c = wall_list_.candidate[k];
      for (std::int32_t ko = old.start[o]; ko < old.start[o + 1]; ++ko)
        if (old.candidate[ko].wall == c.wall && old.candidate[ko].feature == c.feature) {
          wall_list_.history[k] = old.history[ko];
          if (!old.support_warm.empty()) wall_list_.support_warm[k] = old.support_warm[ko];
          break;
        }
    }
  }
}

void World::wall_contacts_of(std::size_t i, double dt_history, Vec3& f, Vec3& torque, Vec3* wall_force,
                             Vec3* wall_torque) {
  const ParticleState& s = particles_.state;
  const ParticleProperties& pr = particles_.props;
  auto& diss = particles_.energy.dissipated;
  const double r = pr.bound_radius[i];
  const double m = pr.mass[i];
  const std::int32_t end = wall_list_.start[i + 1];

  // With super-quadrics the contact pass has copied the grain's motion into two cache lines
  // (motion_), read there instead of five arrays. Most candidates do not touch: only a contact
  // reads the grain's velocities.
  const Vec3 x = motion_.empty() ? s.x[i] : motion_[i].x;
  auto apply = [&](const Wall& w, std::size_t widx, const ContactGeometry& g, ContactHistory& h) {
    const GrainMotion motion = motion_.empty() ? motion_from_arrays(i) : motion_[i];
    const Vec3 arm = g.point - x;
    const Vec3 vwall = w.velocity_at(g.point);
    const Vec3 vrel_half = motion.v + motion.omega.cross(arm) - vwall;
    const Vec3 vrel_end = motion.v_end + motion.omega_end.cross(arm) - vwall;
    if (h.damping == 0.0) h.damping = normal_damping(pw_terms_, m);
    const ContactResult c = contact_force(pw_terms_, g, vrel_half, vrel_end, h.damping, dt_history, h.xi);
    h.overlap = g.overlap;
    f += c.force;
    torque += arm.cross(c.force);
    wall_force[widx] -= c.force;
    wall_torque[widx] -= (g.point - w.torque_reference).cross(c.force);
    diss[kNormalDashpotPW][i] += c.e_normal;
    diss[kTangentialDashpotPW][i] += c.e_tangential;
    diss[kSlidingPW][i] += c.e_sliding;
    particles_.energy.wall_work[i] += c.force.dot(vwall) * dt_history;
  };
  auto release = [&](ContactHistory& h) {
    diss[kSlidingPW][i] += tangential_elastic_energy(pw_terms_, h.xi);
    h = ContactHistory{};
  };

  const bool sq = pr.shape[i] != ShapeKind::Sphere;
  static const SqBody kNoBody;
  const SqBody& body = sq ? sq_bodies_[i] : kNoBody;  // prepared by the contact pass of this step
  auto sq_touching = [&](SqResult res) {
    if (res == SqResult::Failed) ++sq_failures_;
    return res == SqResult::Touching;
  };

  for (std::int32_t k = wall_list_.start[i]; k < end;) {
    const std::int32_t widx = wall_list_.candidate[k].wall;
    const Wall& w = walls_[widx];
    if (w.kind == WallKind::Mesh) {
      std::int32_t k_end = k;
      while (k_end < end && wall_list_.candidate[k_end].wall == widx) ++k_end;
      auto on_contact = [&](const ContactGeometry& g, ContactHistory& h) { apply(w, widx, g, h); };
      if (!sq) {
        const Vec3 xl = w.to_local(x);
        mesh_contacts(w, xl, r, &wall_list_.candidate[k], &wall_list_.history[k], k_end - k,
                      [&](const Vec3& a, const Vec3& b, const Vec3& c, ContactGeometry& g, ClosestPoint& cp) {
                        return sphere_triangle(xl, r, a, b, c, g, cp);
                      }, on_contact, release);
      } else {
        SqBody local = body;  // the grain in the mesh's frame
        local.centre = w.to_local(x);
        local.rotation = w.pose.orientation.conjugate().toRotationMatrix() * body.rotation;
        mesh_contacts(w, local.centre, r, &wall_list_.candidate[k], &wall_list_.history[k], k_end - k,
                      [&](const Vec3& a, const Vec3& b, const Vec3& c, ContactGeometry& g, ClosestPoint& cp) {
                        return sq_touching(superquadric_triangle(local, a, b, c, g, cp));
                      }, on_contact, release);
      }
      k = k_end;
      continue;
    }
    ContactHistory& h = wall_list_.history[k];
    ContactGeometry g;
    bool touching = false;
    if (w.kind == WallKind::Plane) {
      const Vec3& n = wall_direction_[widx];
      touching = sq ? sq_touching(superquadric_plane(body, w.pose.origin, n, g)) : sphere_plane(x, r, w.pose.origin, n, g);
    } else {
      const Vec3& axis = wall_direction_[widx];
      const double hl = 0.5 * w.cylinder.length, R = w.cylinder.radius;
      const int feature = wall_list_.candidate[k].feature;
      const int side = feature == kCylinderCapLow ? -1 : 1;
      if (feature == kCylinderSide && sq) {
        // Most grains near the side are not on it, and most of those move little against the
        // container (they turn with it): while one cannot have reached the wall, no search.
        CylinderSideWarmStart& warm = wall_list_.support_warm[k];
        const Vec3 centre = w.to_local(x);
        const Quat turn = w.pose.orientation.conjugate() * s.q[i];
        if (!side_out_of_reach(warm, centre, turn, r, R)) {
          touching = sq_touching(superquadric_cylinder_side(body, w.pose.origin, axis, R, hl, g, &warm));
          warm.centre_local = centre, warm.turn_local = turn;
        }
      } else if (feature == kCylinderSide) {
        touching = sphere_cylinder_side(x, r, w.pose.origin, axis, R, hl, g);
      } else {
        touching = sq ? sq_touching(superquadric_cylinder_cap(body, w.pose.origin, axis, R, hl, side, g))
                      : sphere_cylinder_cap(x, r, w.pose.origin, axis, R, hl, side, g);
      }
    }
    if (touching) apply(w, widx, g, h);
    else if (h.overlap > 0 || h.xi.squaredNorm() > 0) release(h);
    ++k;
  }
}

}  // namespace drumroll::dem
