#pragma once
// Verlet half list of particle pairs (i < j) whose bounding spheres come within `skin`, found in
// O(N) with a cell grid, stored as CSR: the partners of i are partner[start[i] .. start[i+1]),
// ascending. The transposed index (entries in which a particle is the partner) lets the force
// gather run per particle, so forces are summed in a fixed order whatever the thread count.
// The list stays valid while no two particles have closed their gap by more than the skin.
#include <cstdint>
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

class NeighborList {
 public:
  void build(const std::vector<Vec3>& x, const std::vector<double>& bound_radius, double skin);

  // Upper bound on how much any pair can have closed its gap since the build; the list is
  // stale once it exceeds the skin. Displacements are measured from their common drift, so a
  // fill translating with its container does not force rebuilds.
  double closing_bound(const std::vector<Vec3>& x) const;

  std::size_t entries() const { return partner.size(); }
  // Entry index of pair (i, j), i < j, or -1.
  std::int64_t find(std::int32_t i, std::int32_t j) const;

  std::vector<std::int32_t> start;     // N + 1
  std::vector<std::int32_t> partner;   // j > i for each entry
  std::vector<std::int32_t> in_start;  // N + 1
  std::vector<std::int32_t> in_entry;  // entries where the particle is the partner, ascending

  const CellGrid& grid() const { return grid_; }

 private:
  CellGrid grid_;
  std::vector<Vec3> x_at_build_;
};

}  // namespace drumroll::dem
