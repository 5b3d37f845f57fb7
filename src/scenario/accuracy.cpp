#include "scenario/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

// Each quantity's unit in the bands, and the units a request may use with their factor to it.
struct QuantityUnits {
  const char* band_unit;
  std::vector<std::pair<std::string, double>> accepted;
};

const std::map<std::string, QuantityUnits>& quantities() {
  static const std::map<std::string, QuantityUnits> q = {
      {"distance", {"%", {{"%", 1.0}}}},
      {"dissipated", {"%", {{"%", 1.0}}}},
      {"stop_time", {"ms", {{"ms", 1.0}, {"s", 1000.0}}}},
      {"event_1", {"ms", {{"ms", 1.0}, {"s", 1000.0}}}},
      {"event_2", {"ms", {{"ms", 1.0}, {"s", 1000.0}}}},
      {"event_3", {"ms", {{"ms", 1.0}, {"s", 1000.0}}}},
      {"tangential_share", {"absolute", {{"", 1.0}}}},
  };
  return q;
}

[[noreturn]] void refuse(const std::string& part, const std::string& why) {
  throw InputError("--accuracy " + part + ": " + why);
}

std::string known_quantities() {
  std::string s;
  for (const auto& [name, u] : quantities()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

}  // namespace

std::vector<Tolerance> parse_accuracy(const std::string& spec) {
  std::vector<Tolerance> out;
  std::stringstream in(spec);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos || eq == 0) refuse(part, "expected quantity=tolerance, e.g. distance=2%");
    Tolerance t;
    t.quantity = part.substr(0, eq), t.text = part;
    const auto q = quantities().find(t.quantity);
    if (q == quantities().end()) refuse(part, "unknown quantity '" + t.quantity + "' (known: " + known_quantities() + ")");
    const std::string value = part.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || !std::isfinite(v)) refuse(part, "the tolerance is not a number");
    if (v < 0) refuse(part, "a tolerance cannot be negative");
    const std::string unit(end);
    const auto& accepted = q->second.accepted;
    const auto u = std::find_if(accepted.begin(), accepted.end(), [&](const auto& a) { return a.first == unit; });
    if (u == accepted.end()) {
      std::string units;
      for (const auto& a : accepted) units += (units.empty() ? "" : " or ") + (a.first.empty() ? "no unit" : a.first);
      refuse(part, "'" + t.quantity + "' takes " + units + (unit.empty() ? "" : ", not '" + unit + "'"));
    }
    t.limit = v * u->second;
    out.push_back(t);
  }
  if (out.empty()) refuse("'" + spec + "'", "expected quantity=tolerance, e.g. distance=2%");
  return out;
}

LevelChoice choose_level(const std::vector<Tolerance>& request, const std::string& bands_file) {
  std::ifstream in(bands_file);
  if (!in) {
    throw InputError("--accuracy: no measured error bands in " + bands_file +
                     " (validation/sweeps/fidelity_bands*.toml and validation/fidelity_bands.py measure them; "
                     "scenes with bands: " + scenes_with_bands() + ")");
  }
  nlohmann::json bands;
  try {
    bands = nlohmann::json::parse(in).at("levels");
  } catch (const std::exception& e) {
    throw InputError("--accuracy: " + bands_file + " is not a bands file: " + e.what());
  }
  struct Candidate {
    std::string level;
    double cost;
    bool meets = true;
    std::string reached;
  };
  std::vector<Candidate> levels;
  for (const auto& [level, b] : bands.items()) {
    Candidate c{level, b.value("particle_steps", 0.0), true, ""};
    for (const Tolerance& t : request) {
      const auto& e = b.at("expected_error");
      if (!e.contains(t.quantity))
        throw InputError("--accuracy " + t.text + ": " + bands_file + " has no band for '" + t.quantity + "'");
      const auto& worst = e[t.quantity].at("worst");
      std::ostringstream o;
      o << std::setprecision(3);  // a band is a few per cent or ms: three digits say it
      if (worst.is_null()) {
        c.meets = false, o << t.quantity << " not measured";
      } else {
        const double w = worst.get<double>();
        c.meets = c.meets && w <= t.limit;
        o << t.quantity << " within " << w << " " << quantities().at(t.quantity).band_unit;
      }
      c.reached += (c.reached.empty() ? "" : ", ") + o.str();
    }
    levels.push_back(c);
  }
  std::sort(levels.begin(), levels.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::string missed;
  for (const Candidate& c : levels) {
    if (c.meets)
      return {c.level, c.level + " (worst seed: " + c.reached + ")" + (missed.empty() ? "" : "; cheaper: " + missed)};
    missed += (missed.empty() ? "" : "; ") + c.level + " " + c.reached;
  }
  std::string spec;
  for (const Tolerance& t : request) spec += (spec.empty() ? "" : ",") + t.text;
  throw InputError("--accuracy " + spec + ": no level meets it (" + missed + "; bands: " + bands_file + ")");
}

LevelBand level_band(const std::string& level, const std::string& bands_file) {
  LevelBand b;
  b.source = bands_file;
  std::ifstream in(bands_file);
  nlohmann::json levels;
  if (in) {
    try {
      levels = nlohmann::json::parse(in).at("levels");
    } catch (const std::exception&) {
      levels = nullptr;
    }
  }
  if (!levels.is_object() || !levels.contains(level)) {
    b.text = "not measured for this scene (" + bands_file + " is missing or has no '" + level +
             "'; validation/sweeps/fidelity_bands*.toml measure the bands; scenes with bands: " +
             scenes_with_bands() + ")";
    return b;
  }
  const nlohmann::json& l = levels[level];
  b.measured = true, b.json = l.dump();
  std::ostringstream o;
  o << std::setprecision(3);
  o << "worst of " << l.value("seeds", nlohmann::json::array()).size() << " seeds against the publication level:";
  bool first = true;
  for (const auto& [q, e] : l.at("expected_error").items()) {
    if (e.at("worst").is_null()) continue;
    const std::string unit = e.value("unit", "");
    o << (first ? " " : ", ") << q << " " << e.at("worst").get<double>() << (unit == "absolute" ? "" : " " + unit);
    first = false;
  }
  // The publication level from one seed: a seed against itself has no scatter to show.
  if (first) o << " none measured yet (a level's own seed scatter needs two seeds or more)";
  b.text = o.str();
  return b;
}

std::string bands_file_for(const std::string& scene) {
  return (std::filesystem::path(DRUMROLL_BANDS_DIR) / scene / "bands.json").string();
}

std::string scenes_with_bands() {
  std::vector<std::string> scenes;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(DRUMROLL_BANDS_DIR, ec))
    if (std::filesystem::exists(e.path() / "bands.json")) scenes.push_back(e.path().filename().string());
  std::sort(scenes.begin(), scenes.end());
  std::string s;
  for (const std::string& n : scenes) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace drumroll
