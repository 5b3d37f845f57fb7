#pragma once
// `--accuracy distance=2%,stop_time=20ms`: the cheapest fidelity level whose measured error band
// (validation/fidelity_bands.py's bands.json) meets every stated tolerance. Bands are measured
// per scene (BANDS_DIR/SCENE/bands.json, SCENE the scenario file's stem): a band measured on one
// scene is not applied to another.
#include <string>
#include <utility>
#include <vector>

namespace drumroll {

struct Tolerance {
  std::string quantity;  // distance, stop_time, dissipated, tangential_share, event_1, event_2, event_3
  double limit = 0;      // in the band's unit: per cent, ms, or absolute (the share)
  std::string text;      // as written
};

// Parses "q=value[unit],q=value[unit]"; throws InputError naming --accuracy and the part that is
// wrong (an unknown quantity, a missing or wrong unit, a negative or non-numeric tolerance).
std::vector<Tolerance> parse_accuracy(const std::string& spec);

struct LevelChoice {
  std::string level;
  std::string why;  // one line: what the level's band gives for each request, and what cheaper levels missed
};

// The cheapest level (fewest particle-steps) whose worst error over its seeds is within every
// tolerance. Throws InputError when the bands file is missing or unreadable, when it lacks a
// requested quantity, or when no level meets the request (saying what each level reaches).
LevelChoice choose_level(const std::vector<Tolerance>& request, const std::string& bands_file);

struct LevelBand {
  bool measured = false;
  std::string json;    // the level's entry of the bands file (seeds, expected_error, cost)
  std::string text;    // "worst of 3 seeds against publication: distance 5.7 %, ..." or why there is none
  std::string source;  // the bands file
};

// The error band of `level` in `bands_file`; not measured when the file or the level is missing.
LevelBand level_band(const std::string& level, const std::string& bands_file);

// The bands file of SCENE in this source tree: validation/report/fidelity_bands/SCENE/bands.json.
std::string bands_file_for(const std::string& scene);

// The scenes of this source tree that have a bands file, sorted ("none" when none).
std::string scenes_with_bands();

}  // namespace drumroll
