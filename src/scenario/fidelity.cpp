#include "scenario/fidelity.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "scenario/input_error.hpp"

namespace drumroll {

namespace {

// One knob's value at each level, draft / design / publication, as TOML values. The values
// come from the measured trades in validation/studies/: speed_accuracy.md (spheres: step,
// grains at equal fill mass, sub-steps), sq_time_step.md (super-quadrics: 0.15 publication, 0.3
// design), contact_carry.md (8 steps, 3e-4: -0.9 % distance, -0.07 % dissipation).
struct Knob {
  const char* key;
  const char* draft;
  const char* design;
  const char* publication;
};

int level_index(const std::string& level) {
  const auto& names = fidelity_levels();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == level) return static_cast<int>(i);
  return -1;
}

const char* value_at(const Knob& k, int level) { return level == 0 ? k.draft : level == 1 ? k.design : k.publication; }

// The shortest text that reads back as the same value (0.1, not 0.10000000000000001).
std::string text_of(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, f->get()).ptr);
  }
  std::ostringstream o;
  n.visit([&](const auto& v) { o << v; });
  return o.str();
}

// Sets root[key] (a dotted path of tables) to the TOML value `value`, creating tables.
void set_value(toml::table& root, const std::string& key, const std::string& value) {
  toml::table* t = &root;
  std::string rest = key;
  for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
    const std::string head = rest.substr(0, dot);
    if (!t->get(head)) t->insert(head, toml::table{});
    t = t->get(head)->as_table();
  }
  toml::table parsed = toml::parse("v = " + value);
  t->insert_or_assign(rest, *parsed.get("v"));
}

bool is_superquadric(const toml::node* shape) { return shape && shape->value<std::string>() == "superquadric"; }

}  // namespace

const std::vector<std::string>& fidelity_levels() {
  static const std::vector<std::string> names = {"draft", "design", "publication"};
  return names;
}

FidelityDef apply_fidelity(toml::table& root, const std::string& file, const std::vector<std::string>& set_keys) {
  FidelityDef f;
  const toml::node* node = root.at_path("simulation.fidelity").node();
  if (!node) return f;
  const auto name = node->value<std::string>();
  const int level = name ? level_index(*name) : -1;
  if (level < 0)
    throw_key_error(file, "simulation.fidelity", text_of(*node), "must be one of \"draft\", \"design\", \"publication\"");
  f.level = *name;

  auto present = [&](const std::string& key) { return root.at_path(key).node() != nullptr; };
  auto given = [&](const std::string& key) { return std::find(set_keys.begin(), set_keys.end(), key) != set_keys.end(); };
  // A level from the command line replaces the file's values of its knobs; one in the file
  // yields to them. A knob given with --set wins either way.
  const bool level_from_command_line = given("simulation.fidelity");
  auto set = [&](const std::string& key, const std::string& value) {
    const toml::node* n = root.at_path(key).node();
    if (n && (given(key) || !level_from_command_line)) {
      f.kept.emplace_back(key, text_of(*n));
    } else {
      set_value(root, key, value);
      f.applied.emplace_back(key, value);
    }
  };
  auto apply = [&](const Knob& k) {
    if (*value_at(k, level)) set(k.key, value_at(k, level));
  };

  // The grain model first: the step and the carry depend on whether the grains stay super-quadrics.
  // A settled bed (particles.from) holds the grains it was saved with: its [particles] shape
  // says which they are, as for the generated bed it came from.
  const bool bed = present("particles"), generated = bed && !present("particles.from");
  const bool sq_population = bed && is_superquadric(root.at_path("particles.shape").node());
  if (generated && sq_population) apply({"particles.spheres_of_equal_volume", "true", "false", "false"});
  if (generated) apply({"particles.coarse_grain", "2.0", "1.0", "1.0"});
  bool superquadrics = sq_population && !(generated && root.at_path("particles.spheres_of_equal_volume").value_or(false));
  if (const toml::array* grains = root.at_path("particle").as_array())
    for (const toml::node& g : *grains)
      if (const toml::table* t = g.as_table(); t && is_superquadric(t->get("shape"))) superquadrics = true;

  if (!present("simulation.dt")) {
    if (superquadrics) apply({"simulation.dt_fraction", "0.3", "0.3", "0.15"});
    else apply({"simulation.dt_fraction", "0.2", "0.1", "0.05"});
  }
  if (superquadrics) {
    apply({"simulation.contact_carry_steps", "8", "8", "0"});
    if (level < 2) apply({"simulation.contact_carry_motion", "3e-4", "3e-4", ""});  // no carry at publication
  }
  const bool free_container =
      present("container") && root.at_path("motion.mode").value_or(std::string("free")) == "free";
  if (free_container) apply({"motion.substeps", "5", "5", "1"});
  return f;
}

std::string fidelity_text(const FidelityDef& f) {
  auto list = [](const std::vector<std::pair<std::string, std::string>>& kv) {
    std::string s;
    for (const auto& [k, v] : kv) s += (s.empty() ? "" : ", ") + k + " = " + v;
    return s;
  };
  std::string text = "fidelity " + f.level + ": " + (f.applied.empty() ? "sets nothing" : "set " + list(f.applied));
  if (!f.kept.empty()) text += "; kept as given: " + list(f.kept);
  return text;
}

}  // namespace drumroll
