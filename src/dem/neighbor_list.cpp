#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <cmath>

namespace drumroll::dem {

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& bound_radius,
                         double skin) {
  const std::int32_t n = static_cast<std::int32_t>(x.size());
  x_at_build_ = x;
  double rmax = 0;
  for (double r : bound_radius) rmax = std::max(rmax, r);
  grid_.build(x, 2.0 * rmax + skin, std::max<std::size_t>(8 * x.size(), 4096));
  const auto& cstart = grid_.start();
  const auto& csorted = grid_.sorted();
  const Eigen::Vector3i dims = grid_.dims();
  const double h = grid_.cell_size();

  start.assign(n + 1, 0);
  // Slabs: layers across the major axis, grouped as thick as the longest reach (in cells).
  int reach_max = 1;
  for (std::int32_t i = 0; i < n; ++i)
    reach_max = std::max(reach_max, static_cast<int>(std::ceil((bound_radius[i] + rmax + skin) / h)));
  slab_start.clear();
  int current = -1;
  for (std::int32_t i = 0; i < n; ++i) {
    const int slab = grid_.layer(grid_.coords_of(x[i])) / reach_max;
    if (slab < current) throw std::logic_error("NeighborList::build: particles are not sorted by cell");
    while (current < slab) slab_start.push_back(i), ++current;
  }
  slab_start.push_back(n);
  // Sorted by this grid's cells (as World keeps them), every grain of a lower-numbered cell has
  // a lower index: the scan of each row of cells starts past i.
  bool cell_ordered = true;
  for (std::int32_t s = 0; s < n && cell_ordered; ++s) cell_ordered = csorted[s] == s;
  std::vector<std::vector<std::int32_t>> local;
  std::vector<std::int32_t> block_begin;
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      local.resize(nt);
      block_begin.resize(nt + 1);
      for (int k = 0; k <= nt; ++k) block_begin[k] = static_cast<std::int32_t>((std::int64_t(n) * k) / nt);
    }
    std::vector<std::int32_t>& out = local[t];
    std::size_t used = 0;
    const int a0 = grid_.axis(0), a1 = grid_.axis(1), a2 = grid_.axis(2);
    for (std::int32_t i = block_begin[t]; i < block_begin[t + 1]; ++i) {
      const Vec3 xi = x[i];
      const double ri = bound_radius[i];
      // Cells within reach of i: the pair cutoff is ri + rj + skin <= ri + rmax + skin.
      const int reach = static_cast<int>(std::ceil((ri + rmax + skin) / h));
      const Eigen::Vector3i c = grid_.coords_of(xi);
      Eigen::Vector3i lo, hi, cell;
      for (int k = 0; k < 3; ++k) lo[k] = std::max(0, c[k] - reach), hi[k] = std::min(dims[k] - 1, c[k] + reach);
      const std::size_t first = used;
      // Rows of cells along the fastest axis, in increasing cell order: each row's grains are
      // one contiguous range of the sorted order. Sorted by cell, a grain's index is its place
      // in that order, so rows before i hold no partner j > i and the partners come out in
      // ascending order; otherwise they are sorted afterwards.
      for (cell[a2] = lo[a2]; cell[a2] <= hi[a2]; ++cell[a2])
        for (cell[a1] = lo[a1]; cell[a1] <= hi[a1]; ++cell[a1]) {
          cell[a0] = lo[a0];
          const int row_first = grid_.index(cell.x(), cell.y(), cell.z());
          std::int32_t s0 = cstart[row_first];
          const std::int32_t s1 = cstart[row_first + hi[a0] - lo[a0] + 1];
          if (cell_ordered) s0 = std::max(s0, i + 1);
          if (s0 >= s1) continue;
          if (out.size() < used + static_cast<std::size_t>(s1 - s0)) out.resize(2 * (used + s1 - s0) + 4096);
          std::int32_t* o = out.data();
          for (std::int32_t s = s0; s < s1; ++s) {
            const std::int32_t j = cell_ordered ? s : csorted[s];
            const double cut = ri + bound_radius[j] + skin;
            // Written always, kept if in reach: no branch on the distance.
            o[used] = j;
            used += (j > i) & ((x[j] - xi).squaredNorm() < cut * cut);
          }
        }
      if (!cell_ordered) std::sort(out.begin() + first, out.begin() + used);
      start[i + 1] = static_cast<std::int32_t>(used - first);
    }
    out.resize(used);
  }
  for (std::int32_t i = 0; i < n; ++i) start[i + 1] += start[i];
  partner.resize(start[n]);
  const int nt = static_cast<int>(local.size());
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t)
    std::copy(local[t].begin(), local[t].end(), partner.begin() + start[block_begin[t]]);
}

double NeighborList::closing_bound(const std::vector<Vec3>& x) const {
  const std::int64_t n = static_cast<std::int64_t>(x.size());
  if (x.size() != x_at_build_.size()) return HUGE_VAL;
  if (n < 2) return 0.0;
  // Centre c of the displacements' bounding box; |d_i - d_j| <= 2 max |d - c| for every pair.
  // (min/max reductions do not depend on the order, so the answer is thread-count independent.)
  double lx = HUGE_VAL, ly = HUGE_VAL, lz = HUGE_VAL, hx = -HUGE_VAL, hy = -HUGE_VAL, hz = -HUGE_VAL;
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 d = x[i] - x_at_build_[i];
    lx = std::min(lx, d.x()), ly = std::min(ly, d.y()), lz = std::min(lz, d.z());
    hx = std::max(hx, d.x()), hy = std::max(hy, d.y()), hz = std::max(hz, d.z());
  }
  const Vec3 c(0.5 * (lx + hx), 0.5 * (ly + hy), 0.5 * (lz + hz));
  double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (std::int64_t i = 0; i < n; ++i) worst = std::max(worst, (x[i] - x_at_build_[i] - c).squaredNorm());
  return 2.0 * std::sqrt(worst);
}

std::int64_t NeighborList::find(std::int32_t i, std::int32_t j) const {
  const auto b = partner.begin() + start[i], e = partner.begin() + start[i + 1];
  const auto it = std::lower_bound(b, e, j);
  return (it != e && *it == j) ? static_cast<std::int64_t>(it - partner.begin()) : -1;
}

}  // namespace drumroll::dem
