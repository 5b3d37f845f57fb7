#pragma once
// The stopping-distance scene: a short, light container (the paper's radius, 0.1 m long, 60 g)
// with a fill of 2 mm spheres, released 0.25 m up a 15 degree ramp. Rolling resistance 0.2 mm
// (a plastic tube on a hard floor, about 0.5 % of the radius) lets the rocking of the eccentric
// fill die out, so the container comes to rest.
#include <string>

namespace drumroll::test {

inline std::string stop_scene(int grains, int seed, double t_end = 4.5) {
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
seed = )" + std::to_string(seed) + R"(
settle_time = 0.15
[ramp]
angle_deg = 15.0
length = 0.3
friction = 0.8
[floor]
length = 3.0
[container]
inner_radius = 0.0375
inner_length = 0.1
outer_radius = 0.040
mass = 0.06
inertia = 0.96e-4
rolling_resistance = 2e-4
start_distance = 0.25
[stop]
end_run = true
[output]
series_every = 1e-3
)";
}

}  // namespace drumroll::test
