#pragma once
// Tiny-scene fixtures: build a world straight from scenario text, step it, read it back.
#include <sstream>
#include <string>

#include "dem/world.hpp"
#include "run/scene.hpp"
#include "scenario/scenario.hpp"

namespace drumroll::test {

inline Scene scene_from(const std::string& toml, const std::string& file = "test.toml") {
  std::ostringstream log;
  const Scenario s = parse_scenario(toml, file);
  return build_scene(s, std::nullopt, log);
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
