#pragma once
// What a shape-pair test hands the force law: where two surfaces touch and how deeply.
#include "dem/math.hpp"

namespace drumroll::dem {

struct ContactGeometry {
  Vec3 normal = Vec3::UnitZ();  // unit normal pointing from the partner into particle i
  double overlap = 0.0;         // penetration depth, > 0 when touching [m]
  Vec3 point = Vec3::Zero();    // contact point, world frame [m]
};

}  // namespace drumroll::dem
