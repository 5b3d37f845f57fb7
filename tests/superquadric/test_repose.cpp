// Angle of repose by a collapse test: a column of grains settled against a gate slumps when the
// gate is pulled away, and its surface comes to rest at the angle of repose. Super-quadrics,
// which interlock, must stand steeper than spheres of the same volume and friction (the seed's
// reason for using them).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "support/fixtures.hpp"

using namespace drumroll;

namespace {

std::string column(bool spheres) {
  return std::string(R"(
[simulation]
dt_fraction = 0.04
[contact]
k_n = 600.0
restitution = 0.5
friction = 0.7
[particles]
shape = "superquadric"
spheres_of_equal_volume = )") + (spheres ? "true" : "false") + R"(
count = 400
major_axis_min = 0.8e-3
major_axis_max = 1.6e-3
seed = 9
region_min = [0.0, 0.0, -0.005]
region_max = [0.01, 0.2, 0.005]
settle_time = 0.3
settle_speed = 0.005
[[wall]]
type = "plane"
normal = [0, 1, 0]
[[wall]]
type = "plane"
normal = [1, 0, 0]
[[wall]]
type = "plane"
name = "gate"
point = [0.01, 0, 0]
normal = [-1, 0, 0]
[[wall]]
type = "plane"
point = [0, 0, -0.005]
normal = [0, 0, 1]
[[wall]]
type = "plane"
point = [0, 0, 0.005]
normal = [0, 0, -1]
)";
}

// Slope of the heap's free surface: the highest grain in bins along x, fitted by a line over the
// part of the profile between 15 % and 85 % of the heap's height.
double surface_angle(const dem::World& w) {
  const auto& x = w.particles().state.x;
  double xmax = 0, hmax = 0;
  for (const Vec3& p : x) xmax = std::max(xmax, p.x()), hmax = std::max(hmax, p.y());
  const int bins = 24;
  std::vector<double> top(bins, -1.0);
  for (const Vec3& p : x) {
    const int b = std::min(bins - 1, static_cast<int>(p.x() / xmax * bins));
    if (b >= 0) top[b] = std::max(top[b], p.y());
  }
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int b = 0; b < bins; ++b) {
    if (top[b] < 0.15 * hmax || top[b] > 0.85 * hmax) continue;
    const double xc = (b + 0.5) * xmax / bins;
    n += 1, sx += xc, sy += top[b], sxx += xc * xc, sxy += xc * top[b];
  }
  if (n < 3) return 0.0;
  return std::atan(-(n * sxy - sx * sy) / (n * sxx - sx * sx)) * 180.0 / kPi;
}

double angle_of(bool spheres) {
  Scene scene = test::scene_from(column(spheres));
  dem::World& w = *scene.world;
  w.walls()[2].twist.velocity = Vec3(0.5, 0, 0);  // pull the gate away
  test::run_for(w, 0.4);
  return surface_angle(w);
}

}  // namespace

TEST_CASE("super-quadrics stand at a steeper angle of repose than spheres", "[superquadric][long]") {
  const double sq = angle_of(false), sph = angle_of(true);
  WARN("angle of repose (collapse test): super-quadrics " << sq << " deg, spheres of equal volume " << sph << " deg");
  CHECK(sq > sph + 3.0);
  CHECK(sq > 10.0);
}
