#include "io/settled_bed.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/hdf5_file.hpp"
#include "scenario/input_error.hpp"

namespace drumroll::io {

namespace {
std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[3 * i] = v[i].x(), out[3 * i + 1] = v[i].y(), out[3 * i + 2] = v[i].z();
  return out;
}
}  // namespace

void write_settled_bed(const std::string& path, const dem::Particles& p, const dem::WallPose& frame) {
  const std::size_t n = p.size();
  const Quat inv = frame.orientation.conjugate();
  std::vector<Vec3> x(n), v(n), w(n);
  std::vector<double> q(4 * n), shape(n), blockiness(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = inv * (p.state.x[i] - frame.origin);
    v[i] = inv * p.state.v[i];
    w[i] = inv * p.state.omega[i];
    const Quat ql = inv * p.state.q[i];
    q[4 * i] = ql.w(), q[4 * i + 1] = ql.x(), q[4 * i + 2] = ql.y(), q[4 * i + 3] = ql.z();
    shape[i] = static_cast<double>(p.props.shape[i]);
    blockiness[i] = p.props.blockiness[i];
  }
  // The bed may be saved into a folder the run has not made yet (its own --out, or a new one).
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  H5Handle f = create_file(path);
  write_attribute(f.get(), "kind", "drumroll settled bed");
  H5Handle g = create_group(f.get(), "particles");
  write_matrix(g.get(), "position", flatten(x).data(), n, 3);
  write_matrix(g.get(), "velocity", flatten(v).data(), n, 3);
  write_matrix(g.get(), "angular_velocity", flatten(w).data(), n, 3);
  write_matrix(g.get(), "orientation", q.data(), n, 4);
  write_matrix(g.get(), "half_axes", flatten(p.props.half_axes).data(), n, 3);
  write_matrix(g.get(), "blockiness", blockiness.data(), n, 1);
  write_matrix(g.get(), "shape", shape.data(), n, 1);
  write_matrix(g.get(), "mass", p.props.mass.data(), n, 1);
}

dem::Particles read_settled_bed(const std::string& path, const dem::WallPose& frame) {
  dem::Particles p;
  try {
    H5Handle f = open_file(path, false);
    if (!exists(f.get(), "/particles/position")) throw InputError(path + ": not a drumroll settled bed (no /particles)");
    std::size_t n, c;
    const auto x = read_doubles(f.get(), "/particles/position", n, c);
    const auto v = read_doubles(f.get(), "/particles/velocity", n, c);
    const auto w = read_doubles(f.get(), "/particles/angular_velocity", n, c);
    const auto q = read_doubles(f.get(), "/particles/orientation", n, c);
    const auto h = read_doubles(f.get(), "/particles/half_axes", n, c);
    const auto nb = read_doubles(f.get(), "/particles/blockiness", n, c);
    const auto shape = read_doubles(f.get(), "/particles/shape", n, c);
    const auto mass = read_doubles(f.get(), "/particles/mass", n, c);
    p.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xl(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      const Quat ql(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      const Vec3 hl(h[3 * i], h[3 * i + 1], h[3 * i + 2]);
      const Vec3 pos = frame.origin + frame.orientation * xl;
      const Vec3 vel = frame.orientation * Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      const Vec3 om = frame.orientation * Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
      const Quat qq = frame.orientation * ql;
      if (static_cast<int>(shape[i]) == static_cast<int>(dem::ShapeKind::Sphere)) {
        dem::SphereSpec s;
        s.radius = hl.x();
        s.density = mass[i] / (4.0 / 3.0 * kPi * std::pow(hl.x(), 3));
        s.position = pos, s.velocity = vel, s.angular_velocity = om, s.orientation = qq;
        p.add_sphere(s);
      } else {
        dem::SuperquadricSpec s;
        s.half_axes = hl, s.blockiness = nb[i];
        s.density = 1.0;
        s.position = pos, s.velocity = vel, s.angular_velocity = om, s.orientation = qq;
        p.add_superquadric(s);
        // Density from the stored mass: the unit-density mass is the volume.
        const double vol = p.props.mass.back();
        p.props.mass.back() = mass[i];
        p.props.inv_mass.back() = 1.0 / mass[i];
        p.props.inertia.back() *= mass[i] / vol;
        p.props.inv_inertia.back() = p.props.inertia.back().cwiseInverse();
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read settled bed: " + e.what());
  }
  return p;
}

}  // namespace drumroll::io
