#pragma once
// A bag of named arrays: what each part of a run (the DEM world, the container motion, the
// container log, the run loop) needs to continue exactly where it was. Parts write their state
// into it and read it back; checkpoint_file.cpp stores it in HDF5 bit for bit. Keys are dotted
// paths ("world.particles.x"); vectors are stored flattened, quaternions as (w, x, y, z).
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/math.hpp"

namespace drumroll::restart {

// A checkpoint that cannot be used (missing, damaged, from another version or scenario).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> ints;

  void put(const std::string& key, double v) { reals[key] = {v}; }
  void put(const std::string& key, std::vector<double> v) { reals[key] = std::move(v); }
  void put_int(const std::string& key, std::int64_t v) { ints[key] = {v}; }
  void put_ints(const std::string& key, std::vector<std::int64_t> v) { ints[key] = std::move(v); }
  void put(const std::string& key, const Vec3& v) { reals[key] = {v.x(), v.y(), v.z()}; }
  void put(const std::string& key, const Quat& q) { reals[key] = {q.w(), q.x(), q.y(), q.z()}; }
  void put(const std::string& key, const std::optional<double>& v) {
    reals[key] = v ? std::vector<double>{*v} : std::vector<double>{};
  }
  void put(const std::string& key, const std::vector<Vec3>& v) {
    std::vector<double> flat(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < 3; ++k) flat[3 * i + k] = v[i][k];
    reals[key] = std::move(flat);
  }
  void put(const std::string& key, const std::vector<Quat>& v) {
    std::vector<double> flat(4 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      flat[4 * i] = v[i].w(), flat[4 * i + 1] = v[i].x(), flat[4 * i + 2] = v[i].y(), flat[4 * i + 3] = v[i].z();
    reals[key] = std::move(flat);
  }
  template <class Int>
  void put_int_array(const std::string& key, const std::vector<Int>& v) {
    ints[key] = std::vector<std::int64_t>(v.begin(), v.end());
  }

  const std::vector<double>& real_array(const std::string& key) const { return find(reals, key); }
  const std::vector<std::int64_t>& int_array(const std::string& key) const { return find(ints, key); }
  double real(const std::string& key) const { return single(real_array(key), key); }
  std::int64_t integer(const std::string& key) const { return single(int_array(key), key); }
  std::optional<double> optional_real(const std::string& key) const {
    const auto& v = real_array(key);
    if (v.empty()) return std::nullopt;
    return v[0];
  }
  Vec3 vec3(const std::string& key) const {
    const auto& v = sized(real_array(key), 3, key);
    return Vec3(v[0], v[1], v[2]);
  }
  Quat quat(const std::string& key) const {
    const auto& v = sized(real_array(key), 4, key);
    return Quat(v[0], v[1], v[2], v[3]);
  }
  std::vector<Vec3> vec3_array(const std::string& key, std::size_t n) const {
    const auto& v = sized(real_array(key), 3 * n, key);
    std::vector<Vec3> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    return out;
  }
  std::vector<Quat> quat_array(const std::string& key, std::size_t n) const {
    const auto& v = sized(real_array(key), 4 * n, key);
    std::vector<Quat> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = Quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
    return out;
  }
  template <class Int>
  std::vector<Int> int_array_as(const std::string& key) const {
    const auto& v = int_array(key);
    return std::vector<Int>(v.begin(), v.end());
  }

 private:
  template <class Map>
  static const typename Map::mapped_type& find(const Map& m, const std::string& key) {
    const auto it = m.find(key);
    if (it == m.end()) throw CheckpointError("the checkpoint has no entry '" + key + "'");
    return it->second;
  }
  template <class T>
  static const std::vector<T>& sized(const std::vector<T>& v, std::size_t n, const std::string& key) {
    if (v.size() != n)
      throw CheckpointError("checkpoint entry '" + key + "' has " + std::to_string(v.size()) +
                            " values, expected " + std::to_string(n));
    return v;
  }
  template <class T>
  static T single(const std::vector<T>& v, const std::string& key) { return sized(v, 1, key)[0]; }
};

}  // namespace drumroll::restart
