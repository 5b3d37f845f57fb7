#pragma once
// Random grains of the paper's population for the super-quadric contact tests: major half axis
// 0.4-0.8 mm, aspect 0.8-1, blockiness 2.5-5, random orientation; and random directions.
#include <random>

#include "dem/math.hpp"

namespace drumroll::test {

struct PaperGrainShape {
  Vec3 half_axes;
  double n;
  Quat q;
};

inline PaperGrainShape random_paper_shape(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PaperGrainShape g;
  const double a = 0.4e-3 + 0.4e-3 * u(rng);
  g.half_axes = Vec3(a, a * (0.8 + 0.2 * u(rng)), a * (0.8 + 0.2 * u(rng)));
  g.n = 2.5 + 2.5 * u(rng);
  g.q = Quat(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
  return g;
}

inline Vec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace drumroll::test
