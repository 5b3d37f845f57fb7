#include "scenario/units.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace drumroll {

namespace {
struct Unit {
  double scale;
  Dimension dim;
};

const std::map<std::string, Unit>& unit_table() {
  static const std::map<std::string, Unit> t = {
      {"m", {1, dim::kLength}},       {"cm", {1e-2, dim::kLength}},   {"mm", {1e-3, dim::kLength}},
      {"um", {1e-6, dim::kLength}},   {"km", {1e3, dim::kLength}},    {"kg", {1, dim::kMass}},
      {"g", {1e-3, dim::kMass}},      {"mg", {1e-6, dim::kMass}},     {"s", {1, dim::kTime}},
      {"ms", {1e-3, dim::kTime}},     {"us", {1e-6, dim::kTime}},     {"ns", {1e-9, dim::kTime}},
      {"min", {60, dim::kTime}},      {"h", {3600, dim::kTime}},      {"N", {1, {1, 1, -2}}},
      {"kN", {1e3, {1, 1, -2}}},      {"mN", {1e-3, {1, 1, -2}}},     {"J", {1, dim::kEnergy}},
      {"mJ", {1e-3, dim::kEnergy}},   {"W", {1, {2, 1, -3}}},         {"Pa", {1, {-1, 1, -2}}},
      {"rad", {1, dim::kNone}},       {"deg", {M_PI / 180.0, dim::kNone}},
      {"rpm", {2 * M_PI / 60.0, dim::kRate}}, {"Hz", {1, dim::kRate}},
  };
  return t;
}

Dimension scaled(const Dimension& d, int p) { return {d.length * p, d.mass * p, d.time * p}; }
Dimension add(const Dimension& a, const Dimension& b) {
  return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

// One factor such as "m", "m^3", "s2", "kg".
bool parse_factor(const std::string& tok, double& scale, Dimension& d, std::string& error) {
  std::string name = tok;
  int power = 1;
  const auto caret = tok.find('^');
  if (caret != std::string::npos) {
    name = tok.substr(0, caret);
    char* end = nullptr;
    power = static_cast<int>(std::strtol(tok.c_str() + caret + 1, &end, 10));
    if (*end != '\0' || power == 0) return error = "bad exponent in '" + tok + "'", false;
  } else if (!tok.empty() && std::isdigit(static_cast<unsigned char>(tok.back()))) {
    name = tok.substr(0, tok.size() - 1);
    power = tok.back() - '0';
  }
  if (name == "\xC2\xB5m") name = "um";
  if (name == "\xC2\xB5s") name = "us";
  const auto it = unit_table().find(name);
  if (it == unit_table().end()) return error = "unknown unit '" + name + "'", false;
  scale = std::pow(it->second.scale, power);
  d = scaled(it->second.dim, power);
  return true;
}

bool parse_product(const std::string& text, double& scale, Dimension& d, std::string& error) {
  scale = 1;
  d = dim::kNone;
  std::string tok;
  std::stringstream ss(text);
  bool any = false;
  while (std::getline(ss, tok, '*')) {
    std::stringstream words(tok);
    std::string w;
    while (words >> w) {
      double s;
      Dimension fd;
      if (!parse_factor(w, s, fd, error)) return false;
      scale *= s;
      d = add(d, fd);
      any = true;
    }
  }
  if (!any) error = "missing unit";
  return any;
}
}  // namespace

std::string describe(const Dimension& d) {
  if (d == dim::kNone) return "dimensionless";
  if (d == dim::kLength) return "length [m]";
  if (d == dim::kMass) return "mass [kg]";
  if (d == dim::kTime) return "time [s]";
  if (d == dim::kVelocity) return "velocity [m/s]";
  if (d == dim::kAcceleration) return "acceleration [m/s^2]";
  if (d == dim::kRate) return "angular velocity [rad/s]";
  if (d == dim::kStiffness) return "stiffness [N/m]";
  if (d == dim::kDensity) return "density [kg/m^3]";
  if (d == dim::kInertia) return "moment of inertia [kg m^2]";
  if (d == dim::kEnergy) return "energy [J]";
  std::ostringstream o;
  o << "m^" << d.length << " kg^" << d.mass << " s^" << d.time;
  return o.str();
}

std::optional<Quantity> parse_quantity(const std::string& text, std::string& error) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin) {
    error = "expected a number with a unit, e.g. \"37.5 mm\"";
    return std::nullopt;
  }
  std::string unit(end);
  const auto first = unit.find_first_not_of(' ');
  if (first == std::string::npos) {
    error = "missing unit";
    return std::nullopt;
  }
  unit = unit.substr(first);
  const auto slash = unit.find('/');
  double num_scale = 1, den_scale = 1;
  Dimension num = dim::kNone, den = dim::kNone;
  if (slash == std::string::npos) {
    if (!parse_product(unit, num_scale, num, error)) return std::nullopt;
  } else {
    if (slash > 0 && unit.find_first_not_of(' ') != slash &&
        !parse_product(unit.substr(0, slash), num_scale, num, error))
      return std::nullopt;
    if (!parse_product(unit.substr(slash + 1), den_scale, den, error)) return std::nullopt;
  }
  Quantity q;
  q.value = number * num_scale / den_scale;
  q.dimension = add(num, scaled(den, -1));
  return q;
}

}  // namespace drumroll
