#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <cmath>

#include "dem/best_fit_rotation.hpp"

namespace drumroll::dem {

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& bound_radius,
                         double skin, const CellGrid* sorted_by) {
  const std::int32_t n = static_cast<std::int32_t>(x.size());
  x_at_build_ = x;
  double rmax = 0;
  for (double r : bound_radius) rmax = std::max(rmax, r);
  const bool given = sorted_by != nullptr && n > 0 && sorted_by->start().back() == n;
  if (!given) grid_.build(x, 2.0 * rmax + skin, std::max<std::size_t>(8 * x.size(), 4096));
  const CellGrid& grid = given ? *sorted_by : grid_;
  const auto& cstart = grid.start();
  const auto& csorted = grid.sorted();
  const Eigen::Vector3i dims = grid.dims();
  const double h = grid.cell_size();

  start.assign(n + 1, 0);
  // Slabs: layers across the major axis, grouped as thick as the longest reach (in cells).
  int reach_max = 1;
  for (std::int32_t i = 0; i < n; ++i)
    reach_max = std::max(reach_max, static_cast<int>(std::ceil((bound_radius[i] + rmax + skin) / h)));
  slab_start.clear();
  if (given) {
    // Sorted by cell, a layer's grains are its cells' range of the order, and the last layer
    // holds the grain farthest along the axis: the same slabs as grain by grain below.
    const std::int64_t cells_per_layer = std::int64_t(dims[grid.axis(0)]) * dims[grid.axis(1)];
    for (int layer = 0; layer < grid.layers(); layer += reach_max) slab_start.push_back(cstart[layer * cells_per_layer]);
  } else {
    int current = -1;
    for (std::int32_t i = 0; i < n; ++i) {
      const int slab = grid.layer(grid.coords_of(x[i])) / reach_max;
      if (slab < current) throw std::logic_error("NeighborList::build: particles are not sorted by cell");
      while (current < slab) slab_start.push_back(i), ++current;
    }
  }
  slab_start.push_back(n);
  // Sorted by this grid's cells (as World keeps them), every grain of a lower-numbered cell has
  // a lower index: the scan of each row of cells starts past i.
  bool cell_ordered = true;
  for (std::int32_t s = 0; s < n && cell_ordered && !given; ++s) cell_ordered = csorted[s] == s;
  std::vector<std::vector<std::int32_t>>& local = thread_partners_;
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
    const int a0 = grid.axis(0), a1 = grid.axis(1), a2 = grid.axis(2);
    for (std::int32_t i = block_begin[t]; i < block_begin[t + 1]; ++i) {
      const Vec3 xi = x[i];
      const double ri = bound_radius[i];
      // Cells within reach of i: the pair cutoff is ri + rj + skin <= ri + rmax + skin.
      const int reach = static_cast<int>(std::ceil((ri + rmax + skin) / h));
      const Eigen::Vector3i c = grid.coords_of(xi);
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
          const int row_first = grid.index(cell.x(), cell.y(), cell.z());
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
  index_owners();
}

void NeighborList::index_owners() {
  const std::int32_t n = static_cast<std::int32_t>(start.size()) - 1;
  owner.resize(partner.size());
#pragma omp parallel for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) std::fill(owner.begin() + start[i], owner.begin() + start[i + 1], i);
}

void NeighborList::restore(std::vector<std::int32_t> start_in, std::vector<std::int32_t> partner_in,
                           std::vector<std::int32_t> slab_start_in, std::vector<Vec3> x_at_build) {
  const std::size_t n = x_at_build.size();
  bool csr = start_in.size() == n + 1 && start_in.front() == 0 &&
             static_cast<std::size_t>(start_in.back()) == partner_in.size();
  for (std::size_t i = 0; csr && i < n; ++i) csr = start_in[i] <= start_in[i + 1];
  for (std::size_t k = 0; csr && k < partner_in.size(); ++k)
    csr = partner_in[k] >= 0 && static_cast<std::size_t>(partner_in[k]) < n;
  if (!csr) throw std::invalid_argument("the pair list does not index its grains");
  start = std::move(start_in), partner = std::move(partner_in), slab_start = std::move(slab_start_in);
  x_at_build_ = std::move(x_at_build);
  index_owners();
}

namespace {

// Keeps the two largest values seen, first >= second.
inline void keep_top_two(double v, double& first, double& second) {
  if (v > first) second = first, first = v;
  else if (v > second) second = v;
}

// Upper bounds on max |d_i - d_j| over pairs of distinct grains, for each of two displacement
// fields d_i = displacements(i)[f]: the two largest distances from the centre of the field's
// bounding box, added. Both fields go in the same two passes. (min/max reductions do not depend
// on the order, so the answers are thread-count independent.)
template <class Displacements>
std::array<double, 2> spread_bounds(std::int64_t n, const Displacements& displacements) {
  double lx0 = HUGE_VAL, ly0 = HUGE_VAL, lz0 = HUGE_VAL, hx0 = -HUGE_VAL, hy0 = -HUGE_VAL, hz0 = -HUGE_VAL;
  double lx1 = HUGE_VAL, ly1 = HUGE_VAL, lz1 = HUGE_VAL, hx1 = -HUGE_VAL, hy1 = -HUGE_VAL, hz1 = -HUGE_VAL;
  bool finite = true;  // min and max skip a NaN: it must be looked for
#pragma omp parallel for schedule(static) reduction(min : lx0, ly0, lz0, lx1, ly1, lz1) \
    reduction(max : hx0, hy0, hz0, hx1, hy1, hz1) reduction(&& : finite)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::array<Vec3, 2> d = displacements(i);
    finite = finite && d[0].allFinite() && d[1].allFinite();
    lx0 = std::min(lx0, d[0].x()), ly0 = std::min(ly0, d[0].y()), lz0 = std::min(lz0, d[0].z());
    hx0 = std::max(hx0, d[0].x()), hy0 = std::max(hy0, d[0].y()), hz0 = std::max(hz0, d[0].z());
    lx1 = std::min(lx1, d[1].x()), ly1 = std::min(ly1, d[1].y()), lz1 = std::min(lz1, d[1].z());
    hx1 = std::max(hx1, d[1].x()), hy1 = std::max(hy1, d[1].y()), hz1 = std::max(hz1, d[1].z());
  }
  if (!finite) return {HUGE_VAL, HUGE_VAL};
  const Vec3 c0(0.5 * (lx0 + hx0), 0.5 * (ly0 + hy0), 0.5 * (lz0 + hz0));
  const Vec3 c1(0.5 * (lx1 + hx1), 0.5 * (ly1 + hy1), 0.5 * (lz1 + hz1));
  double first[2] = {0, 0}, second[2] = {0, 0};  // squared distances
#pragma omp parallel
  {
    double f[2] = {0, 0}, s[2] = {0, 0};
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < n; ++i) {
      const std::array<Vec3, 2> d = displacements(i);
      keep_top_two((d[0] - c0).squaredNorm(), f[0], s[0]);
      keep_top_two((d[1] - c1).squaredNorm(), f[1], s[1]);
    }
#pragma omp critical
    for (int k = 0; k < 2; ++k) keep_top_two(f[k], first[k], second[k]), keep_top_two(s[k], first[k], second[k]);
  }
  return {std::sqrt(first[0]) + std::sqrt(second[0]), std::sqrt(first[1]) + std::sqrt(second[1])};
}

}  // namespace

double NeighborList::closing_bound(const std::vector<Vec3>& x) const {
  const std::int64_t n = static_cast<std::int64_t>(x.size());
  if (x.size() != x_at_build_.size()) return HUGE_VAL;
  if (n < 2) return 0.0;
  // Distances are the same in any rotated frame: for every rotation R, |x_i - x_j| >=
  // |x0_i - x0_j| - |u_i - u_j| with u_i = R^T x_i - x0_i (x0: the positions at the build). So
  // the displacements are measured both in the lab frame and after the rotation that best
  // carries the fill from x0 to x, and the smaller bound is kept: a fill turning rigidly with
  // its container closes no gap. (3000 grains centrifuging in a drum at omega^2 R / g = 10,
  // 0.4 s: 3576 rebuilds against 5284 with the lab-frame bound alone, twice the largest spread;
  // some grains always fly.)
  const Mat3 R = best_fit_rotation(x_at_build_, x);
  const Vec3 origin = x_at_build_[0];
  const std::array<double, 2> bound = spread_bounds(n, [&](std::int64_t i) -> std::array<Vec3, 2> {
    return {x[i] - x_at_build_[i], R.transpose() * (x[i] - origin) - (x_at_build_[i] - origin)};
  });
  // Non-finite positions give HUGE_VAL: stale, so that the rebuild's check names the grain.
  return std::min(bound[0], bound[1]);
}

std::int64_t NeighborList::find(std::int32_t i, std::int32_t j) const {
  const auto b = partner.begin() + start[i], e = partner.begin() + start[i + 1];
  const auto it = std::lower_bound(b, e, j);
  return (it != e && *it == j) ? static_cast<std::int64_t>(it - partner.begin()) : -1;
}

}  // namespace drumroll::dem
