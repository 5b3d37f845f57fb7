#pragma once
// Generated grain beds: shapes drawn from the population's distributions (seeded), placed without
// overlap on a lattice in the fill region, lowest sites first, ready to settle under gravity.
#include <optional>
#include <vector>

#include "dem/particles.hpp"
#include "dem/wall.hpp"
#include "scenario/scenario.hpp"

namespace drumroll {

struct PopulationInfo {
  std::int64_t count = 0;
  double solid_volume = 0;     // sum of grain volumes [m^3]
  double mass = 0;             // [kg]
  double container_volume = 0; // [m^3], 0 if there is no container
  std::optional<double> fill_requested;
  double packing_fraction = 0.6;  // assumed solid fraction of the bed
  // Fraction of the container the bed occupies at the assumed packing.
  double bed_fill() const { return container_volume > 0 ? solid_volume / packing_fraction / container_volume : 0; }
};

// `container` is the wall the grains fill (nullptr: use the region box of the definition).
dem::Particles generate_population(const PopulationDef& def, const std::vector<dem::Wall>& walls,
                                   const dem::Wall* container, const Vec3& gravity,
                                   const std::string& file, PopulationInfo& info);

}  // namespace drumroll
