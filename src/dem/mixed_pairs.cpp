#include <algorithm>
#include <vector>

#include "dem/contact_pass.hpp"
#include "dem/pair_lanes.hpp"
#include "dem/sphere_geometry.hpp"
#include "dem/superquadric_contact.hpp"
#include "dem/superquadric_pair_lanes.hpp"

namespace drumroll::dem {

namespace {

// How many candidates ahead the mixed loop's screening fetches the partner (its prepared body,
// three cache lines, and position) and the warm start. The screening waits on these loads, not
// on arithmetic, so fetching them ahead shortens the paper scene's pair phase (bench/README.md).
constexpr std::int32_t kScreenAhead = 8;

// A candidate of the mixed loop that adds to its grains: touching, just come apart (its
// history still active), or waiting for its super-quadric solve (job >= 0).
struct LivePair {
  std::int32_t i, k, job;
  bool touching;
  ContactGeometry geometry;
};

// The same from the grains' motion records (mixed loop: the geometry is given, so the bounding
// radii are not needed).
void load_lane(PairLanes& p, int l, const GrainMotion& a, const GrainMotion& b, const ContactHistory& h) {
  for (int d = 0; d < 3; ++d) {
    p.xi[d][l] = a.x[d], p.xj[d][l] = b.x[d];
    p.vi[d][l] = a.v[d], p.wi[d][l] = a.omega[d];
    p.vj[d][l] = b.v[d], p.wj[d][l] = b.omega[d];
    p.vi_end[d][l] = a.v_end[d], p.wi_end[d][l] = a.omega_end[d];
    p.vj_end[d][l] = b.v_end[d], p.wj_end[d][l] = b.omega_end[d];
    p.spring[d][l] = h.xi[d];
  }
  p.inv_mi[l] = a.inv_mass, p.inv_mj[l] = b.inv_mass;
  p.damping[l] = h.damping;
}

}  // namespace

void ContactPass::mixed_pairs(std::int64_t first, std::int64_t end, std::int64_t& failures) {
  // Each thread keeps its lists between steps: no allocation once they have grown.
  static thread_local std::vector<LivePair> live;
  static thread_local std::vector<SqWarmJob> jobs;
  static thread_local std::vector<SqResult> job_results;
  static thread_local std::vector<ContactGeometry> job_geometry;
  live.clear();
  jobs.clear();
  const std::int32_t entries = static_cast<std::int32_t>(w_.nlist_.entries());
  for (std::int64_t i = first; i < end; ++i) {
    const bool sphere_i = pr_.shape[i] == ShapeKind::Sphere;
    const Vec3 xi = s_.x[i];
    const double ri = pr_.bound_radius[i];
    const StepMotion motion_i{xi, s_.v[i], s_.omega[i], ri};  // for the slack and the carry
    for (std::int32_t k = w_.nlist_.start[i]; k < w_.nlist_.start[i + 1]; ++k) {
      if (k + kScreenAhead < entries) {
        const std::int32_t ja = w_.nlist_.partner[k + kScreenAhead];
        const char* body = reinterpret_cast<const char*>(&w_.sq_bodies_[ja]);
        __builtin_prefetch(body);
        __builtin_prefetch(body + 64);
        __builtin_prefetch(body + 128);
        __builtin_prefetch(&w_.motion_[ja]);
        __builtin_prefetch(&w_.pair_warm_[k + kScreenAhead]);
      }
      const std::int32_t j = w_.nlist_.partner[k];
      const SqBody& body_j = w_.sq_bodies_[j];  // its centre and bounding radius: those of s and pr
      const GrainMotion& mj = w_.motion_[j];  // its v and omega
      LivePair e{static_cast<std::int32_t>(i), k, -1, false, {}};
      if (sphere_i && body_j.sphere) {
        e.touching = sphere_sphere(xi, ri, body_j.centre, body_j.bound, e.geometry);
      } else {
        SuperquadricWarmStart& warm = w_.pair_warm_[k];
        const double reach = ri + body_j.bound;
        Vec3 x = Vec3::Zero();
        double lambda = 1.0;
        if ((body_j.centre - xi).squaredNorm() >= reach * reach) {
          // Bounding spheres apart. The slack is not kept up to date meanwhile, so it is
          // void; the bound it would take from the spheres is ~0 where they start to overlap.
          if (warm.slack != 0) warm.slack = 0;
        } else if (warm.slack > 0 &&
                   (warm.slack = std::max(
                        warm.slack - separation_loss(motion_i, {body_j.centre, mj.v, mj.omega, body_j.bound}, dt_),
                        0.0)) > 0) {
          // Known to be apart: no solve while the margin lasts. (A spent margin is 0, not
          // negative: a negative slack is a touching pair's overlap, for the carry.)
        } else if (carry_ && !sphere_i && !body_j.sphere &&
                   carry_superquadric_contact(w_.sq_bodies_[i], body_j, motion_i,
                                              {body_j.centre, mj.v, mj.omega, body_j.bound}, dt_,
                                              w_.settings_.carry, warm, e.geometry)) {
          e.touching = true;  // last step's geometry, carried (superquadric_contact.hpp)
        } else if (const SqScreen screen = screen_superquadric_pair(w_.sq_bodies_[i], body_j, warm, x, lambda);
                   screen == SqScreen::Warm && !sphere_i && !body_j.sphere) {
          e.job = static_cast<std::int32_t>(jobs.size());
          jobs.push_back({static_cast<std::int32_t>(i), j, &warm, x, lambda});
        } else if (screen != SqScreen::Apart) {
          const SqResult res = solve_superquadric_pair(w_.sq_bodies_[i], body_j, warm, screen, x, lambda, e.geometry);
          failures += (res == SqResult::Failed);
          e.touching = res == SqResult::Touching;
        }
      }
      // Apart with no contact to release: nothing to add (known from the activity byte, as for
      // spheres, without loading the history).
      if (e.touching || e.job >= 0 || w_.pair_active_[k] == PairActivity::Active) live.push_back(e);
    }
  }
  failures += solve_warm_superquadric_pairs(w_.sq_bodies_, jobs, job_results, job_geometry);
  // The live pairs' forces, kPairLanes at a time, added to the grains in list order.
  static thread_local PairLanes lanes;
  std::int32_t current = live.empty() ? 0 : live[0].i;
  GrainSums sum;
  for (std::size_t e0 = 0; e0 < live.size(); e0 += kPairLanes) {
    const int m = static_cast<int>(std::min<std::size_t>(kPairLanes, live.size() - e0));
    for (int l = 0; l < m; ++l) {
      const LivePair& e = live[e0 + l];
      if (e0 + l + kPrefetchAhead < live.size()) {  // what the pair ahead will read and write
        const LivePair& ahead = live[e0 + l + kPrefetchAhead];
        const std::int32_t ja = w_.nlist_.partner[ahead.k];
        __builtin_prefetch(&w_.pair_history_[ahead.k]);
        __builtin_prefetch(&s_.f[ja], 1);
        __builtin_prefetch(&s_.torque[ja], 1);
        __builtin_prefetch(&w_.motion_[ja]);
        __builtin_prefetch(reinterpret_cast<const char*>(&w_.motion_[ja]) + 64);
        __builtin_prefetch(&diss_[kNormalDashpotPP][ja], 1);
        __builtin_prefetch(&diss_[kTangentialDashpotPP][ja], 1);
        __builtin_prefetch(&diss_[kSlidingPP][ja], 1);
      }
      const bool job = e.job >= 0;
      const ContactGeometry& g = job ? job_geometry[e.job] : e.geometry;
      load_lane(lanes, l, w_.motion_[e.i], w_.motion_[w_.nlist_.partner[e.k]], w_.pair_history_[e.k]);
      lanes.touching[l] = job ? job_results[e.job] == SqResult::Touching : e.touching;
      for (int d = 0; d < 3; ++d) lanes.normal[d][l] = g.normal[d], lanes.point[d][l] = g.point[d];
      lanes.overlap[l] = g.overlap;
    }
    solve_pairs_at_contacts(law_, dt_history_, lanes);
    for (int l = 0; l < m; ++l) {
      const LivePair& e = live[e0 + l];
      if (e.i != current) {
        add_sums(current, sum);
        sum = GrainSums{}, current = e.i;
      }
      add_lane(lanes, l, sum, e.k);
      w_.pair_active_[e.k] = lanes.touching[l] ? PairActivity::Active : PairActivity::Apart;
    }
  }
  if (!live.empty()) add_sums(current, sum);
}

}  // namespace drumroll::dem
