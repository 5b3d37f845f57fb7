#include "dem/contact_pass.hpp"

#include <algorithm>
#include <vector>

#include "dem/pair_lanes.hpp"
#include "dem/sphere_geometry.hpp"

namespace drumroll::dem {

namespace {

struct PairRef {
  std::int32_t i, k;  // grain i and its list entry k
};

// Pair (i, j) with history h into lane l.
void load_lane(PairLanes& p, int l, const ParticleState& s, const ParticleProperties& pr,
               std::int32_t i, std::int32_t j, const ContactHistory& h) {
  for (int d = 0; d < 3; ++d) {
    p.xi[d][l] = s.x[i][d], p.xj[d][l] = s.x[j][d];
    p.vi[d][l] = s.v[i][d], p.wi[d][l] = s.omega[i][d];
    p.vj[d][l] = s.v[j][d], p.wj[d][l] = s.omega[j][d];
    p.vi_end[d][l] = s.v_end[i][d], p.wi_end[d][l] = s.omega_end[i][d];
    p.vj_end[d][l] = s.v_end[j][d], p.wj_end[d][l] = s.omega_end[j][d];
    p.spring[d][l] = h.xi[d];
  }
  p.ri[l] = pr.bound_radius[i], p.rj[l] = pr.bound_radius[j];
  p.inv_mi[l] = pr.inv_mass[i], p.inv_mj[l] = pr.inv_mass[j];
  p.damping[l] = h.damping;
}

}  // namespace

void ContactPass::sphere_pairs(std::int64_t first, std::int64_t end) {
  // Each thread keeps its list between steps: no allocation once it has grown.
  static thread_local std::vector<PairRef> live;
  const NeighborList& list = w_.nlist_;
  const std::int32_t k0 = list.start[first], k1 = list.start[end];
  live.resize(std::max<std::size_t>(live.size(), static_cast<std::size_t>(k1 - k0)));
  std::size_t count = 0;
  // One loop over the range's entries, not one per grain: a grain's few partners would end in a
  // mispredicted exit at every grain.
  for (std::int32_t k = k0; k < k1; ++k) {
    const std::int32_t i = list.owner[k], j = list.partner[k];
    const double reach = pr_.bound_radius[i] + pr_.bound_radius[j];
    const bool keep = ((s_.x[i] - s_.x[j]).squaredNorm() < reach * reach) | (w_.pair_active_[k] == PairActivity::Active);
    live[count] = {i, k};
    count += keep;
  }
  // Then the live pairs' forces, kPairLanes at a time, added to the grains in list order.
  static thread_local PairLanes lanes;
  std::int32_t current = count > 0 ? live[0].i : 0;
  GrainSums sum;
  for (std::size_t e0 = 0; e0 < count; e0 += kPairLanes) {
    const int m = static_cast<int>(std::min<std::size_t>(kPairLanes, count - e0));
    for (int l = 0; l < m; ++l) {
      const std::size_t e = e0 + l;
      // The histories of the live pairs are scattered through the list: fetch ahead.
      if (e + kPrefetchAhead < count) __builtin_prefetch(&w_.pair_history_[live[e + kPrefetchAhead].k]);
      load_lane(lanes, l, s_, pr_, live[e].i, w_.nlist_.partner[live[e].k], w_.pair_history_[live[e].k]);
    }
    solve_sphere_pairs(law_, dt_history_, lanes);
    for (int l = 0; l < m; ++l) {
      const std::int32_t i = live[e0 + l].i, k = live[e0 + l].k;
      if (i != current) {
        add_sums(current, sum);
        sum = GrainSums{}, current = i;
      }
      add_lane(lanes, l, sum, k);
      w_.pair_active_[k] = lanes.touching[l] ? PairActivity::Active : PairActivity::Apart;
    }
  }
  if (count > 0) add_sums(current, sum);
}

}  // namespace drumroll::dem
