#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace drumroll::dem {

void CellGrid::build(const std::vector<Vec3>& x, double min_cell, std::size_t max_cells) {
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (!x.empty()) lo = hi = x[0];
  for (const Vec3& p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec3 extent = hi - lo;
  h_ = min_cell;
  auto cells_for = [&](double h) {
    return (std::floor(extent.x() / h) + 1) * (std::floor(extent.y() / h) + 1) *
           (std::floor(extent.z() / h) + 1);
  };
  while (cells_for(h_) > static_cast<double>(max_cells)) h_ *= 1.26;  // 1.26^3 ~ 2
  lo_ = lo;
  for (int k = 0; k < 3; ++k) dims_[k] = static_cast<int>(std::floor(extent[k] / h_)) + 1;
  order_[0] = 0, order_[1] = 1, order_[2] = 2;
  std::stable_sort(order_, order_ + 3, [&](int a, int b) { return dims_[a] < dims_[b]; });

  const std::size_t ncell = static_cast<std::size_t>(dims_.prod());
  start_.assign(ncell + 1, 0);
  cell_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell_[i] = cell_of(x[i]);
    ++start_[cell_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  sorted_.resize(x.size());
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) sorted_[fill[cell_[i]]++] = static_cast<std::int32_t>(i);
}

Eigen::Vector3i CellGrid::coords_of(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(static_cast<int>(std::floor((p[k] - lo_[k]) / h_)), 0, dims_[k] - 1);
  return c;
}

int CellGrid::cell_of(const Vec3& p) const {
  const Eigen::Vector3i c = coords_of(p);
  return index(c.x(), c.y(), c.z());
}

}  // namespace drumroll::dem
