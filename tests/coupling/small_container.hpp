#pragma once
// A small, fast container scene shared by the coupling tests: the paper's drum on a short ramp
// with a coarse fill of 2 mm spheres.
#include <string>

namespace drumroll::test {

inline std::string small_container(int grains, double t_end = 0.3) {
  return R"(
[simulation]
dt_fraction = 0.05
t_end = )" + std::to_string(t_end) + R"(
[contact]
k_n = 600.0
restitution = 0.75
friction = 0.7
[particles]
count = )" + std::to_string(grains) + R"(
radius = 2.0e-3
density = 1600.0
seed = 4
settle_time = 0.15
[ramp]
angle_deg = 20.0
length = 0.3
friction = 0.8
[floor]
length = 3.0
[container]
inner_radius = 0.0375
inner_length = 0.2
outer_radius = 0.040
mass = 0.15
inertia = 2.4e-4
start_distance = 0.2
[output]
series_every = 1e-3
)";
}

}  // namespace drumroll::test
