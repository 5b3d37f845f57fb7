#include "io/stl_reader.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "scenario/input_error.hpp"

namespace drumroll::io {

namespace {
std::vector<std::array<Vec3, 3>> read_binary(const std::string& path, const std::string& bytes) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() < 84 + 50ull * n) throw InputError(path + ": truncated binary STL");
  std::vector<std::array<Vec3, 3>> out(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + 50ull * t + 12;  // skip the stored normal
    for (int v = 0; v < 3; ++v) {
      float c[3];
      std::memcpy(c, rec + 12 * v, 12);
      out[t][v] = Vec3(c[0], c[1], c[2]);
    }
  }
  return out;
}

std::vector<std::array<Vec3, 3>> read_ascii(const std::string& path, const std::string& text) {
  std::vector<std::array<Vec3, 3>> out;
  std::istringstream in(text);
  std::string line;
  std::array<Vec3, 3> tri;
  int nv = 0, lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (word == "vertex") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) throw InputError(path + ":" + std::to_string(lineno) + ": malformed vertex");
      if (nv >= 3) throw InputError(path + ":" + std::to_string(lineno) + ": facet with more than 3 vertices");
      tri[nv++] = Vec3(x, y, z);
    } else if (word == "endloop") {
      if (nv != 3) throw InputError(path + ":" + std::to_string(lineno) + ": facet without 3 vertices");
      out.push_back(tri);
      nv = 0;
    }
  }
  return out;
}
}  // namespace

std::vector<std::array<Vec3, 3>> read_stl(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open mesh file");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string bytes = ss.str();
  std::vector<std::array<Vec3, 3>> tris;
  // "solid" opens ASCII files, but some binary files start with it too: trust the size first.
  bool binary = bytes.size() >= 84;
  if (binary) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50ull * n;
  }
  tris = binary ? read_binary(path, bytes) : read_ascii(path, bytes);
  if (tris.empty()) throw InputError(path + ": no triangles in mesh file");
  return tris;
}

}  // namespace drumroll::io
