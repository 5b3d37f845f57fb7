// The vector x^p used by the super-quadric shape function against the C library's pow in
// long double, over the range a gauge meets (|y_i / a_i| from 1e-13 to 20, exponents n - 1 of
// blockiness 2 to 10), plus the edge lanes.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dem/fast_pow.hpp"

using drumroll::dem::Lanes;
using drumroll::dem::pow_lanes;

TEST_CASE("pow_lanes agrees with pow to a few ulp times the exponent's size", "[superquadric]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_x(-30.0, 3.0), exponent(1.0, 9.0);
  double worst = 0;  // relative error / (1 + |p log2 x|): the error the reduction itself carries
  for (int i = 0; i < 200000; ++i) {
    const double x = std::exp(log_x(rng)), p = exponent(rng);
    const Lanes xs = {x, 0.5 * x, 0.9 * x, 1.7 * x};
    const Lanes r = pow_lanes(xs, Lanes{} + p);
    for (int l = 0; l < 4; ++l) {
      const long double ref = std::pow(static_cast<long double>(xs[l]), static_cast<long double>(p));
      const double rel = static_cast<double>(std::abs(r[l] - ref) / ref);
      worst = std::max(worst, rel / (1.0 + std::abs(p * std::log2(xs[l]))));
    }
  }
  CHECK(worst < 1e-15);
}

TEST_CASE("pow_lanes: zero, denormal and underflowing lanes give exactly 0, one gives one", "[superquadric]") {
  const Lanes r = pow_lanes(Lanes{0.0, 1e-310, 1.0, 1e-200}, Lanes{} + 2.5);
  CHECK(r[0] == 0.0);
  CHECK(r[1] == 0.0);
  CHECK(r[2] == Approx(1.0).epsilon(1e-15));
  CHECK(r[3] == 0.0);  // 1e-500 is below the normal range
  CHECK(std::isfinite(pow_lanes(Lanes{} + 20.0, Lanes{} + 9.0)[0]));
}
