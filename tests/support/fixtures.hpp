#pragma once
// Tiny-scene fixtures: build a world straight from scenario text, step it, read it back.
#include <sstream>
#include <string>

#include "coupling/motion_factory.hpp"
#include "dem/world.hpp"
#include "run/scene.hpp"
#include "scenario/scenario.hpp"

namespace drumroll::test {

// A free-rolling container on a 20 deg ramp, without grains: scenario tests append [particles].
inline const std::string kRampScene = R"(
[ramp]
angle_deg = 20
length = 0.5
[container]
mass = 0.05
start_distance = 0.3
)";

inline Scene scene_from(const std::string& toml, const std::string& file = "test.toml") {
  std::ostringstream log;
  const Scenario s = parse_scenario(toml, file);
  return build_scene(s, std::nullopt, log);
}

// A scene with its container motion ([container] scenarios).
struct Coupled {
  Scene scene;
  std::unique_ptr<coupling::ContainerMotion> motion;
  void step() {
    motion->before_step(*scene.world);
    scene.world->step();
    motion->after_step(*scene.world);
  }
};

inline Coupled coupled_from(const std::string& toml, const std::vector<Override>& overrides = {}) {
  std::ostringstream log;
  const Scenario s = parse_scenario(toml, "test.toml", overrides);
  Coupled c{build_scene(s, coupling::initial_container_pose(s), log), nullptr};
  c.motion = coupling::make_container_motion(s, *c.scene.world, c.scene.container_wall, log);
  return c;
}

// Index of the particle created as number `id` (the solver may have reordered them).
inline std::size_t index_of(const dem::Particles& p, std::int64_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.props.id[i] == id) return i;
  return p.size();
}

inline void run_for(dem::World& w, double seconds) {
  const auto n = static_cast<std::int64_t>(seconds / w.dt() + 0.5);
  for (std::int64_t k = 0; k < n; ++k) w.step();
}

}  // namespace drumroll::test
