#include "coupling/kinematics_trace.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scenario/input_error.hpp"

namespace {
std::string c_str_number(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}
}  // namespace

namespace drumroll::coupling {

namespace {
std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
}  // namespace

KinematicsTrace KinematicsTrace::load(const std::string& path, double t_end) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the kinematics file");
  std::string line;
  int lineno = 0;
  std::map<std::string, int> column;
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string name;
    int c = 0;
    while (std::getline(ss, name, ',')) column[trim(name)] = c++;
    break;
  }
  for (const char* need : {"t", "vx", "vy", "omega"})
    if (!column.count(need))
      throw InputError(path + ":" + std::to_string(lineno) + ": missing column '" + need +
                       "' (the header must name t, vx, vy, omega)");
  const int ncol = static_cast<int>(column.size());
  KinematicsTrace k;
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const std::string c = trim(cell);
      const double x = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0')
        throw InputError(path + ":" + std::to_string(lineno) + ": '" + c + "' is not a number");
      if (!std::isfinite(x)) throw InputError(path + ":" + std::to_string(lineno) + ": non-finite value '" + c + "'");
      v.push_back(x);
    }
    if (static_cast<int>(v.size()) != ncol)
      throw InputError(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(ncol) + " values, got " +
                       std::to_string(v.size()));
    const double t = v[column["t"]];
    if (!k.t_.empty() && !(t > k.t_.back()))
      throw InputError(path + ":" + std::to_string(lineno) + ": time " + c_str_number(t) + " is not after the previous sample");
    k.t_.push_back(t);
    k.vx_.push_back(v[column["vx"]]);
    k.vy_.push_back(v[column["vy"]]);
    k.w_.push_back(v[column["omega"]]);
  }
  if (k.t_.size() < 2) throw InputError(path + ": needs at least two samples");
  if (std::abs(k.t_.front()) > 1e-9) throw InputError(path + ": the trace must start at t = 0 (the release)");
  if (k.t_.back() < t_end - 1e-9)
    throw InputError(path + ": the trace ends at t = " + c_str_number(k.t_.back()) + " s, before simulation.t_end = " +
                     c_str_number(t_end) + " s");
  k.x_.assign(k.t_.size(), 0), k.y_.assign(k.t_.size(), 0), k.a_.assign(k.t_.size(), 0);
  for (std::size_t i = 1; i < k.t_.size(); ++i) {
    const double h = k.t_[i] - k.t_[i - 1];
    k.x_[i] = k.x_[i - 1] + 0.5 * h * (k.vx_[i] + k.vx_[i - 1]);
    k.y_[i] = k.y_[i - 1] + 0.5 * h * (k.vy_[i] + k.vy_[i - 1]);
    k.a_[i] = k.a_[i - 1] + 0.5 * h * (k.w_[i] + k.w_[i - 1]);
  }
  return k;
}

KinematicsAt KinematicsTrace::at(double t) const {
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  const std::size_t i = std::min(hi == 0 ? 0 : hi - 1, t_.size() - 2);
  const double h = t_[i + 1] - t_[i];
  const double tau = std::clamp(t - t_[i], 0.0, h);
  const double s = tau / h;
  KinematicsAt out;
  out.vx = vx_[i] + s * (vx_[i + 1] - vx_[i]);
  out.vy = vy_[i] + s * (vy_[i + 1] - vy_[i]);
  out.omega = w_[i] + s * (w_[i + 1] - w_[i]);
  // Exact integral of the linear segment from t_i to t: v_i tau + (v_{i+1} - v_i) tau^2 / (2 h).
  auto integral = [&](const std::vector<double>& v, const std::vector<double>& cum) {
    return cum[i] + v[i] * tau + 0.5 * (v[i + 1] - v[i]) * tau * tau / h;
  };
  out.dx = integral(vx_, x_);
  out.dy = integral(vy_, y_);
  out.dangle = integral(w_, a_);
  return out;
}

}  // namespace drumroll::coupling
