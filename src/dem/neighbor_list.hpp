#pragma once
// Verlet half list of particle pairs (i < j) whose bounding spheres come within `skin`, found in
// O(N) with a cell grid, stored as CSR: the partners of i are partner[start[i] .. start[i+1]),
// ascending. The list stays valid while no two particles have closed their gap by more than the
// skin.
//
// Particles must be sorted by cell when the list is built (World does so). Then they fall into
// contiguous slabs across the grid's longest axis, each as thick as the longest pair reach, and
// every pair (i, j > i) has j in i's slab or the next: slabs two apart can be processed in
// parallel with each thread writing to both grains of its pairs, in an order that does not
// depend on the thread count.
#include <cstdint>
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/math.hpp"

namespace drumroll::dem {

class NeighborList {
 public:
  // sorted_by (optional): a grid that x has just been sorted by, cell by cell (World sorts with
  // the cell size this list would choose): the list uses it instead of building its own, and
  // takes its slabs from the grid's cell counts instead of locating every grain again.
  void build(const std::vector<Vec3>& x, const std::vector<double>& bound_radius, double skin,
             const CellGrid* sorted_by = nullptr);

  // Upper bound on how much any pair can have closed its gap since the build; the list is
  // stale once it exceeds the skin. Displacements are measured from their common drift and
  // also after the fill's best-fit rotation since the build, so a fill translating or turning
  // with its container does not force rebuilds.
  double closing_bound(const std::vector<Vec3>& x) const;

  std::size_t entries() const { return partner.size(); }
  // Entry index of pair (i, j), i < j, or -1.
  std::int64_t find(std::int32_t i, std::int32_t j) const;

  std::vector<std::int32_t> start;       // N + 1
  std::vector<std::int32_t> partner;     // j > i for each entry
  // i for each entry: a pass over a range of entries reads it instead of walking start, whose
  // few entries a grain would end in a mispredicted loop exit every grain.
  std::vector<std::int32_t> owner;
  std::vector<std::int32_t> slab_start;  // particles of slab s: [slab_start[s], slab_start[s+1])

  // Checkpoints: the positions the list was built at, which closing_bound() measures from.
  const std::vector<Vec3>& positions_at_build() const { return x_at_build_; }
  // A list read back from a checkpoint; throws std::invalid_argument unless start is a CSR index
  // of partner over x.size() grains.
  void restore(std::vector<std::int32_t> start, std::vector<std::int32_t> partner, std::vector<std::int32_t> slab_start,
               std::vector<Vec3> x_at_build);

 private:
  void index_owners();

  CellGrid grid_;
  std::vector<Vec3> x_at_build_;
  std::vector<std::vector<std::int32_t>> thread_partners_;  // each thread's finds, kept between builds
};

}  // namespace drumroll::dem
