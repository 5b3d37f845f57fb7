#include "sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "scenario/input_error.hpp"

namespace drumroll::sweep {
namespace fs = std::filesystem;

namespace {

// The shortest decimal that reads back as the same double, and still reads as a float.
std::string float_literal(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A TOML value as the literal `--set` parses back to the same value.
std::string literal(const toml::node& n) {
  std::ostringstream o;
  if (const auto* d = n.as_floating_point()) return float_literal(d->get());
  n.visit([&](const auto& v) { o << v; });
  return o.str();
}

// Range points are rounded to 12 digits so 0.1 + 2 * 0.1 prints as 0.3.
std::string range_literal(double v, bool integral) {
  if (integral) return std::to_string(static_cast<long long>(std::llround(v)));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return float_literal(std::strtod(buf, nullptr));
}

// {from, to, count}: count values from `from` to `to` inclusive, evenly spaced.
std::vector<std::string> range_values(const std::string& file, const std::string& key, const toml::table& t) {
  for (const auto& [k, v] : t)
    if (k != "from" && k != "to" && k != "count")
      throw_key_error(file, "vary." + key + "." + std::string(k.str()), literal(v), "a range has only from, to, count");
  const auto from = t["from"].value<double>(), to = t["to"].value<double>();
  const auto count = t["count"].value<std::int64_t>();
  if (!from || !to || !count || !t["count"].is_integer())
    throw InputError(file + ": key 'vary." + key + "': a range needs numbers from, to and an integer count");
  if (*count < 1) throw_key_error(file, "vary." + key + ".count", std::to_string(*count), "must be >= 1");
  const bool integral = t["from"].is_integer() && t["to"].is_integer() &&
                        (*count == 1 || std::fmod(*to - *from, static_cast<double>(*count - 1)) == 0.0);
  std::vector<std::string> out;
  for (std::int64_t i = 0; i < *count; ++i) {
    const double v = *count == 1 ? *from : *from + (*to - *from) * static_cast<double>(i) / static_cast<double>(*count - 1);
    out.push_back(range_literal(v, integral));
  }
  return out;
}

// Flattens [vary]: `contact.friction = [...]` (nested tables) and `"contact.friction" = [...]` alike.
void read_vary(const std::string& file, const toml::table& t, const std::string& prefix, std::vector<Parameter>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* arr = v.as_array()) {
      if (arr->empty()) throw_key_error(file, "vary." + key, "[]", "needs at least one value");
      Parameter p{key, {}};
      for (const auto& e : *arr) p.values.push_back(literal(e));
      out.push_back(p);
    } else if (const auto* sub = v.as_table()) {
      if (sub->contains("from") || sub->contains("to"))  // not "count": particles.count is a key
        out.push_back({key, range_values(file, key, *sub)});
      else
        read_vary(file, *sub, key, out);
    } else {
      throw_key_error(file, "vary." + key, literal(v), "give a list of values or a range {from, to, count}");
    }
  }
}

void read_fixed(const std::string& file, const toml::table& t, const std::string& prefix, std::vector<Override>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) read_fixed(file, *sub, key, out);
    else out.push_back({key, literal(v)});
  }
}

}  // namespace

std::vector<Override> Case::overrides() const {
  std::vector<Override> all = fixed;
  all.insert(all.end(), parameters.begin(), parameters.end());
  return all;
}

SweepSpec load_sweep(const std::string& file) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << file << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(o.str());
  }
  SweepSpec s;
  s.file = file;
  s.name = fs::path(file).stem().string();
  for (const auto& [k, v] : root)
    if (k != "sweep" && k != "set" && k != "vary" && k != "case")
      throw InputError(file + ": unknown table '" + std::string(k.str()) + "' (a sweep has [sweep], [set], [[case]], [vary])");
  const toml::table* sw = root["sweep"].as_table();
  if (!sw) throw InputError(file + ": missing [sweep] with base = \"scenario.toml\"");
  for (const auto& [k, v] : *sw)
    if (k != "base" && k != "out" && k != "parallel" && k != "threads_per_case")
      throw_key_error(file, "sweep." + std::string(k.str()), literal(v), "unknown key (base, out, parallel, threads_per_case)");
  const auto base = (*sw)["base"].value<std::string>();
  if (!base) throw InputError(file + ": key 'sweep.base': the base scenario (a path) is required");
  const fs::path dir = fs::path(file).parent_path();
  s.base_scenario = fs::path(*base).is_absolute() ? *base : (dir / *base).lexically_normal().string();
  if (!fs::exists(s.base_scenario)) throw_key_error(file, "sweep.base", *base, "file not found: " + s.base_scenario);
  s.out_dir = (*sw)["out"].value_or(std::string("out/") + s.name);
  for (const char* key : {"parallel", "threads_per_case"}) {
    const toml::node_view<const toml::node> n = (*sw)[key];
    if (!n) continue;
    if (!n.is_integer() || *n.value<std::int64_t>() < 0)
      throw_key_error(file, std::string("sweep.") + key, literal(*n.node()), "must be an integer >= 0 (0: automatic)");
    (std::string(key) == "parallel" ? s.parallel : s.threads_per_case) = static_cast<int>(*n.value<std::int64_t>());
  }
  if (const toml::table* t = root["set"].as_table()) read_fixed(file, *t, "", s.fixed);
  if (root.contains("case")) {
    const toml::array* cases = root["case"].as_array();
    if (!cases || !cases->is_array_of_tables())
      throw InputError(file + ": key 'case': give linked cases as [[case]] tables");
    for (const auto& c : *cases) {
      std::vector<Override> linked;
      read_fixed(file, *c.as_table(), "", linked);
      s.linked.push_back(linked);
    }
  }
  if (const toml::table* t = root["vary"].as_table()) read_vary(file, *t, "", s.vary);
  for (const std::string& key : parameter_keys(s))
    for (const Override& f : s.fixed)
      if (f.key == key) throw InputError(file + ": key '" + key + "' is both in [set] and varied");
  for (std::size_t i = 0; i < s.vary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.vary[i].key == s.vary[j].key) throw InputError(file + ": key 'vary." + s.vary[i].key + "' is given twice");
  return s;
}

std::vector<std::string> parameter_keys(const SweepSpec& spec) {
  std::vector<std::string> keys;
  const auto add = [&](const std::string& k) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const auto& linked : spec.linked)
    for (const Override& o : linked) add(o.key);
  for (const Parameter& p : spec.vary) add(p.key);
  return keys;
}

std::vector<Case> expand_cases(const SweepSpec& spec) {
  std::size_t product = 1;
  for (const Parameter& p : spec.vary) product *= p.values.size();
  const std::vector<std::vector<Override>> groups = spec.linked.empty() ? std::vector<std::vector<Override>>{{}} : spec.linked;
  std::vector<Case> cases;
  for (const auto& group : groups) {
    for (std::size_t i = 0; i < product; ++i) {
      Case c;
      c.index = static_cast<int>(cases.size());
      char name[32];
      std::snprintf(name, sizeof name, "case_%04d", c.index);
      c.name = name;
      c.fixed = spec.fixed;
      c.parameters = group;
      std::size_t rest = i;
      std::vector<Override> varied(spec.vary.size());
      for (std::size_t k = spec.vary.size(); k-- > 0;) {  // the last key varies fastest
        const Parameter& p = spec.vary[k];
        varied[k] = {p.key, p.values[rest % p.values.size()]};
        rest /= p.values.size();
      }
      c.parameters.insert(c.parameters.end(), varied.begin(), varied.end());
      cases.push_back(c);
    }
  }
  return cases;
}

}  // namespace drumroll::sweep
