#pragma once
// Stand-ins for a generated bed once it has settled, for `check`'s forecast: the run spends its
// steps on the settled bed, but before the run that bed does not exist, and how many contacts
// its grains will have depends on their shapes, sizes and friction. So a sample of the scene's
// own grains is settled in a small box, and copies of it are timed at the scene's grain count.
#include <cstdint>
#include <memory>

#include "dem/world.hpp"
#include "scenario/scenario.hpp"

namespace drumroll {

struct SettledSample {
  std::size_t grains = 0;        // in the sample
  double settle_time = 0;        // simulated time it fell and settled for [s]
  double settle_seconds = 0;     // wall time that took [s]
  // Pairs of grains within their bounding spheres' reach of each other (the pairs the contact
  // pass solves), per grain: in a bed as large as the scene's (the sample's box walls counted as
  // grains: a grain against a wall would have a neighbour there instead), and in the tiles.
  double pairs_per_grain_bed = 0;
  double pairs_per_grain_tiles = 0;
  // The sample laid side by side, as many copies as make the scene's grain count, held in place
  // (masses 1e12 times larger), each grain spinning about its centre at particles.settle_speed
  // at its bounding radius, without walls or gravity.
  std::unique_ptr<dem::World> tiles;
};

// Settles the first min(N, max_grains) grains of `world` under its gravity in a box of plane
// walls (from a loose lattice, until their rms speed is below particles.settle_speed after
// 0.05 s, or 0.3 s), then tiles it to the world's N grains.
SettledSample settle_sample(const dem::World& world, const Scenario& s, std::size_t max_grains = 1000);

// The scene's grains on a loose lattice, held apart and at rest without gravity or walls: a
// step's cost without contacts.
std::unique_ptr<dem::World> grains_apart(const dem::World& world);

// Pairs of the world's grains whose bounding spheres overlap (from its neighbour list).
std::size_t bounding_overlaps(const dem::World& world);

}  // namespace drumroll
