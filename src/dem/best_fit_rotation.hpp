#pragma once
// The rotation that best carries one set of points onto another (Kabsch 1976): R minimising
// sum_i |R (a_i - mean a) - (b_i - mean b)|^2. The neighbour list measures displacements after
// it, so that a fill turning with its container counts as at rest (neighbor_list.hpp).
#include <vector>

#include "dem/math.hpp"

namespace drumroll::dem {

// Exactly orthogonal up to round-off, with determinant +1, for any input: degenerate sets
// (fewer than three points, all on a line) give some rotation, not a failure. The sums run in
// fixed blocks of points, so the answer does not depend on the thread count.
Mat3 best_fit_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

}  // namespace drumroll::dem
