#pragma once
// Fidelity levels: named sets of the knobs that trade accuracy for speed (time-step fraction,
// grain model, coarse-graining, contact carry, coupling sub-steps), applied to the keys a
// scenario leaves unset. A key the scenario sets keeps its value; the level records both.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "scenario/scenario.hpp"

namespace drumroll {

// The level names, cheapest first.
const std::vector<std::string>& fidelity_levels();

// Reads simulation.fidelity from the parsed scenario (after --set) and writes the level's value
// of every knob that applies to this scene. A key given with --set (`set_keys`) keeps its value;
// so does a key of the file, unless the level itself came from the command line
// (--fidelity, or --set simulation.fidelity), which then replaces the file's knob values.
// Throws InputError naming the file, the key and the value for an unknown level.
FidelityDef apply_fidelity(toml::table& root, const std::string& file, const std::vector<std::string>& set_keys);

// One line: "fidelity draft: set k = v, ...; the scenario's own k = v, ...".
std::string fidelity_text(const FidelityDef& f);

}  // namespace drumroll
