#pragma once
// Seeded random numbers with results identical on every platform (std:: distributions are not).
#include <cmath>
#include <cstdint>

#include "dem/math.hpp"

namespace drumroll {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed ^ 0x9E3779B97F4A7C15ull) {}
  // SplitMix64 (Steele, Lea & Flood 2014).
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Uniformly distributed rotation (Shoemake, Graphics Gems III, 1992).
  Quat rotation() {
    const double u1 = uniform(), u2 = 2 * kPi * uniform(), u3 = 2 * kPi * uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Quat(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)).normalized();
  }
  std::uint64_t state() const { return state_; }
  void set_state(std::uint64_t s) { state_ = s; }

 private:
  std::uint64_t state_;
};

}  // namespace drumroll
