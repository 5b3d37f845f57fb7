#pragma once
// Uniform grid of cubic cells over the particles' bounding box, filled by counting sort.
// Used for the O(N) pair search and for spatially sorting particles (cache locality). Cells are
// numbered with the longest axis of the box slowest, so particles sorted by cell fall into
// contiguous "layers" across that axis (the pair loop's parallel slabs).
#include <cstdint>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

class CellGrid {
 public:
  // Cells of edge >= min_cell; the edge grows if the box would need more than max_cells cells
  // (a lone grain far from the rest must not allocate a huge grid).
  void build(const std::vector<Vec3>& x, double min_cell, std::size_t max_cells);

  double cell_size() const { return h_; }
  const Eigen::Vector3i& dims() const { return dims_; }
  int cell_of(const Vec3& p) const;
  Eigen::Vector3i coords_of(const Vec3& p) const;
  int index(int cx, int cy, int cz) const {
    const int c[3] = {cx, cy, cz};
    return (c[order_[2]] * dims_[order_[1]] + c[order_[1]]) * dims_[order_[0]] + c[order_[0]];
  }
  // The k-th axis from fastest to slowest in the cell numbering: cells along axis(0) with the
  // other two coordinates fixed have consecutive indices.
  int axis(int k) const { return order_[k]; }
  // Layer of a cell coordinate along the major (longest) axis, and the number of layers.
  int layer(const Eigen::Vector3i& c) const { return c[order_[2]]; }
  int layers() const { return dims_[order_[2]]; }

  // Particles of cell c: sorted_[start_[c] .. start_[c+1]).
  const std::vector<std::int32_t>& start() const { return start_; }
  const std::vector<std::int32_t>& sorted() const { return sorted_; }

 private:
  Vec3 lo_ = Vec3::Zero();
  double h_ = 1.0;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Ones();
  int order_[3] = {0, 1, 2};  // axes from fastest to slowest in the cell numbering
  std::vector<std::int32_t> start_, sorted_, cell_;
};

}  // namespace drumroll::dem
