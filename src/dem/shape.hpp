#pragma once
// Particle shapes. Spheres are the fast path; super-quadrics (issue 4) carry half axes (a, b, c)
// and one blockiness exponent n: |x/a|^n + |y/b|^n + |z/c|^n = 1 in the body frame.
#include <cstdint>

namespace drumroll::dem {

enum class ShapeKind : std::uint8_t { Sphere = 0, Superquadric = 1 };

inline const char* shape_name(ShapeKind k) {
  return k == ShapeKind::Sphere ? "sphere" : "superquadric";
}

}  // namespace drumroll::dem
